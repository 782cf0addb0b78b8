// A run's time series as the plots read it: columns by name (log.csv's header names, with
// units), so columns added to the log later change nothing here. Reads compare.csv too.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/log_reader.h"
#include "sim/run.h"

namespace vtol::plot {

class RunLog {
 public:
  // Reads a run's log.csv with the one log reader (base/log_reader.h), by the rules the
  // renderer reads it with: every number finite, time increasing. The text column "phase"
  // is not plotted. Throws InputError naming file, line and column.
  static RunLog Read(const std::filesystem::path& log_csv);

  // Reads compare.csv or compare_time.csv (base/csv.h): a header, then rows of finite
  // numbers. Throws InputError naming file, line and column.
  static RunLog ReadSeries(const std::filesystem::path& csv);

  // Every numeric column, from an in-memory log (e.g. `vtolsim table4`'s results).
  static RunLog FromRows(const std::vector<sim::LogRow>& rows);

  // Throws InputError naming the source and the column when there is no such column.
  const std::vector<double>& Column(std::string_view name) const { return log_.Column(name); }
  std::size_t rows() const { return log_.rows; }
  const std::vector<std::string>& names() const { return log_.names; }

 private:
  explicit RunLog(base::LogColumns log) : log_(std::move(log)) {}

  base::LogColumns log_;
};

// Indices of at most about `max_points` rows, evenly spaced, always with the first and the
// last: a 10 ms log has ~12,000 rows, far more than a plot can show.
std::vector<std::size_t> ThinnedRows(std::size_t rows, std::size_t max_points);

}  // namespace vtol::plot
