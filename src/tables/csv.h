// A minimal reader for the comma-separated tables in tables/: a header row, then rows of
// numbers. Errors name the file, the line and the column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vtol::tables {

struct CsvRow {
  int line = 0;                     // 1-based line number in the file
  std::vector<std::string> fields;  // trimmed of surrounding whitespace
};

struct CsvFile {
  std::filesystem::path path;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
};

// Reads the file; throws InputError if it is missing, empty, or a row's field count
// differs from the header's.
CsvFile ReadCsv(const std::filesystem::path& path);

// Throws InputError unless the header is exactly `expected`, naming the first mismatch.
void RequireHeader(const CsvFile& csv, const std::vector<std::string>& expected);

// Parses field `column` of `row` as a finite number; throws InputError naming file, line
// and column otherwise.
double ParseNumber(const CsvFile& csv, const CsvRow& row, std::size_t column);

}  // namespace vtol::tables
