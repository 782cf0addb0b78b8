#include "plot/run_log.h"

#include <algorithm>

#include "base/csv.h"
#include "base/log_schema.h"

namespace vtol::plot {

RunLog RunLog::Read(const std::filesystem::path& log_csv) {
  return RunLog(base::ReadLog(log_csv));
}

RunLog RunLog::ReadSeries(const std::filesystem::path& csv_path) {
  const base::CsvFile csv = base::ReadCsv(csv_path, "comparison file", base::CsvRows::kMayBeNone);
  base::LogColumns series;
  series.path = csv_path;
  series.rows = csv.rows.size();
  for (std::size_t field = 0; field < csv.header.size(); ++field) {
    series.names.emplace_back(csv.header[field]);
    std::vector<double>& column = series.numbers.emplace_back();
    column.reserve(csv.rows.size());
    for (const base::CsvRow& row : csv.rows) column.push_back(base::ParseNumber(csv, row, field));
  }
  return RunLog(std::move(series));
}

RunLog RunLog::FromRows(const std::vector<sim::LogRow>& rows) {
  using Field = double sim::LogRow::*;
  // Every numeric column, as log.csv has them (base/log_schema.h).
  const std::vector<std::pair<std::string_view, Field>> fields = {
#define VTOL_FROM_ROWS_FIELD(name) {base::log_column::name, &sim::LogRow::name},
      VTOL_LOG_NUMBER_COLUMNS(VTOL_FROM_ROWS_FIELD)
#undef VTOL_FROM_ROWS_FIELD
  };
  base::LogColumns log;
  log.path = "in-memory log";
  log.rows = rows.size();
  for (const auto& [name, field] : fields) {
    log.names.emplace_back(name);
    std::vector<double>& column = log.numbers.emplace_back();
    column.reserve(rows.size());
    for (const sim::LogRow& r : rows) column.push_back(r.*field);
  }
  return RunLog(std::move(log));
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
