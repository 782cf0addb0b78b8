// The one reader of comma-separated files: the tables in tables/, a run's schedule.csv,
// `vtolsim compare`'s compare.csv; a run's log.csv is read a line at a time on the same
// rules by base/log_reader.h, for the plots and the renderer alike.
// A header row, then rows with as many fields; blank lines are skipped, fields are trimmed
// of surrounding blanks (and of a pair of double quotes). Every error is an InputError
// naming the file, the line and, for a field, the column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtol::base {

struct CsvRow {
  int line = 0;                          // 1-based line number in the file
  std::vector<std::string_view> fields;  // views into CsvFile::text, trimmed
};

struct CsvFile {
  std::filesystem::path path;
  std::vector<std::string_view> header;  // views into `text`, trimmed
  std::vector<CsvRow> rows;
  // The file's bytes, which header and fields view: shared so that copies and moves of a
  // CsvFile leave the views valid.
  std::shared_ptr<const std::string> text;

  // The index of the header's column `name`, if there is one.
  std::optional<std::size_t> FindColumn(std::string_view name) const;
};

// Whether a file with a header and no data rows is an error (a table) or an empty series
// (a log of a run that stopped at once).
enum class CsvRows { kMayBeNone, kAtLeastOne };

// What ReadCsv reads: the shipped tables are a few KB, a run's schedule.csv and compare.csv
// a few MB. Held whole with a view per field, a file costs several times its size in memory,
// so both its size and its fields are capped.
inline constexpr std::uintmax_t kMaxCsvFileBytes = std::uintmax_t{256} << 20;  // 256 MiB
inline constexpr std::size_t kMaxCsvFields = std::size_t{32} << 20;            // 32 Mi

// Reads `path`. `what` names the kind of file in messages ("table file", "run log").
// Throws InputError when it cannot be opened, has no header, a row's field count differs
// from the header's, it is over the caps above, or (kAtLeastOne) it has no data rows.
CsvFile ReadCsv(const std::filesystem::path& path, std::string_view what,
                CsvRows rows = CsvRows::kAtLeastOne);

// Throws InputError unless the header is exactly `expected`, naming the first mismatch.
void RequireHeader(const CsvFile& csv, const std::vector<std::string>& expected);

// Field `column` of `row` as a finite number; throws InputError naming file, line and
// column otherwise.
double ParseNumber(const CsvFile& csv, const CsvRow& row, std::size_t column);

// What ReadCsv does to one line, for a reader that takes a file a line at a time (the log
// reader, base/log_reader.h, which holds no file's text whole): its fields, trimmed and
// unquoted, into *fields ("a,b," has three, the last empty; a blank line has one, empty).
void SplitCsvLine(std::string_view line, std::vector<std::string_view>* fields);

// `text` as a number as ParseNumber reads one, into *value: decimal, a leading '+' allowed,
// "nan" and "inf" included (the caller decides whether they may be). False for anything
// else: hexadecimal, out of range, trailing characters, empty.
bool ParseCsvNumber(std::string_view text, double* value);

}  // namespace vtol::base
