// A run's time series as the plots read it: columns by name (log.csv's header names, with
// units), so columns added to the log later change nothing here. Reads compare.csv too.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/run.h"

namespace vtol::plot {

class RunLog {
 public:
  // Reads log.csv (base/csv.h). Non-finite numbers (nan, inf) are kept: a run that went
  // non-finite is plotted up to where it did. The text column "phase" is skipped. Throws
  // InputError naming file, line and column on a missing file, a ragged row or a field that
  // is not a number.
  static RunLog Read(const std::filesystem::path& csv);

  // The columns the plots use, from an in-memory log (e.g. `vtolsim table4`'s results).
  static RunLog FromRows(const std::vector<sim::LogRow>& rows);

  // Throws InputError naming the source and the column when there is no such column.
  const std::vector<double>& Column(std::string_view name) const;
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::string source_;  // file name, for error messages
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// Indices of at most about `max_points` rows, evenly spaced, always with the first and the
// last: a 10 ms log has ~12,000 rows, far more than a plot can show.
std::vector<std::size_t> ThinnedRows(std::size_t rows, std::size_t max_points);

}  // namespace vtol::plot
