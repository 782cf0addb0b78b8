#include "plot/run_log.h"

#include <algorithm>

#include "base/csv.h"
#include "base/input_error.h"
#include "base/log_schema.h"

namespace vtol::plot {

RunLog RunLog::Read(const std::filesystem::path& csv_path) {
  const base::CsvFile csv = base::ReadCsv(csv_path, "run log", base::CsvRows::kMayBeNone);
  RunLog log;
  log.source_ = csv_path.string();
  std::vector<std::size_t> numeric_fields;  // all but the text column, the phase
  for (std::size_t field = 0; field < csv.header.size(); ++field) {
    if (csv.header[field] == base::log_column::phase) continue;
    numeric_fields.push_back(field);
    log.names_.emplace_back(csv.header[field]);
  }
  log.columns_.resize(numeric_fields.size());
  for (std::vector<double>& column : log.columns_) column.reserve(csv.rows.size());
  for (const base::CsvRow& row : csv.rows) {
    for (std::size_t c = 0; c < numeric_fields.size(); ++c) {
      log.columns_[c].push_back(base::ParseNumberOrNonFinite(csv, row, numeric_fields[c]));
    }
  }
  return log;
}

RunLog RunLog::FromRows(const std::vector<sim::LogRow>& rows) {
  using Field = double sim::LogRow::*;
  namespace column = base::log_column;
  const std::vector<std::pair<std::string_view, Field>> fields = {
      {column::t_s, &sim::LogRow::t_s},       {column::x_m, &sim::LogRow::x_m},
      {column::h_m, &sim::LogRow::h_m},       {column::hn_m, &sim::LogRow::hn_m},
      {column::vx_mps, &sim::LogRow::vx_mps}, {column::vz_mps, &sim::LogRow::vz_mps}};
  RunLog log;
  log.source_ = "in-memory log";
  for (const auto& [name, field] : fields) {
    log.names_.emplace_back(name);
    std::vector<double>& column = log.columns_.emplace_back();
    column.reserve(rows.size());
    for (const sim::LogRow& r : rows) column.push_back(r.*field);
  }
  return log;
}

const std::vector<double>& RunLog::Column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return columns_[i];
  }
  throw InputError(source_ + ": no column '" + std::string(name) + "'");
}

std::vector<std::size_t> ThinnedRows(std::size_t rows, std::size_t max_points) {
  std::vector<std::size_t> out;
  if (rows == 0) return out;
  const std::size_t step = max_points < 2 ? rows : (rows + max_points - 2) / (max_points - 1);
  for (std::size_t i = 0; i < rows; i += std::max<std::size_t>(step, 1)) out.push_back(i);
  if (out.back() != rows - 1) out.push_back(rows - 1);
  return out;
}

}  // namespace vtol::plot
