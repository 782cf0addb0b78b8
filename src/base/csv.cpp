#include "base/csv.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/input_error.h"

namespace vtol::base {
namespace {

std::string_view Trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

void SplitCsvLine(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string_view field = Trimmed(line.substr(start, comma - start));
    // A pair of double quotes around a field is dropped (a log edited in a spreadsheet).
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
      field = field.substr(1, field.size() - 2);
    }
    fields->push_back(field);
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

// from_chars, which is locale-free and exact, plus the leading '+' it does not take.
bool ParseCsvNumber(std::string_view text, double* value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

std::optional<std::size_t> CsvFile::FindColumn(std::string_view name) const {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return c;
  }
  return std::nullopt;
}

CsvFile ReadCsv(const std::filesystem::path& path, std::string_view what, CsvRows rows) {
  CsvFile csv;
  csv.path = path;
  csv.text = std::make_shared<const std::string>(ReadWholeFile(path, what, kMaxCsvFileBytes));
  const std::string_view text = *csv.text;
  std::vector<std::string_view> fields;
  int line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view line = text.substr(start, newline - start);
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line_number;
    if (Trimmed(line).empty()) continue;
    SplitCsvLine(line, &fields);
    if (csv.header.empty()) {
      csv.header = fields;
      continue;
    }
    if (fields.size() != csv.header.size()) {
      throw InputError(path, line_number,
                       "expected " + std::to_string(csv.header.size()) + " fields, found " +
                           std::to_string(fields.size()));
    }
    if ((csv.rows.size() + 1) * fields.size() > kMaxCsvFields) {
      throw InputError(path, line_number,
                       "more than " + std::to_string(kMaxCsvFields) + " fields: not a " +
                           std::string(what) + " vtolsim reads (its largest have thousands)");
    }
    csv.rows.push_back({line_number, fields});
  }
  if (csv.header.empty()) {
    throw InputError(path, 0, "the " + std::string(what) + " is empty (no header line)");
  }
  if (rows == CsvRows::kAtLeastOne && csv.rows.empty()) {
    throw InputError(path, 0, "the " + std::string(what) + " has a header but no rows");
  }
  return csv;
}

void RequireHeader(const CsvFile& csv, const std::vector<std::string>& expected) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (i >= csv.header.size() || csv.header[i] != expected[i]) {
      const std::string_view found = i < csv.header.size() ? csv.header[i] : std::string_view();
      throw InputError(csv.path, 1,
                       "column " + std::to_string(i + 1) + " should be '" + expected[i] +
                           "', found '" + Excerpt(found) + "'");
    }
  }
  if (csv.header.size() != expected.size()) {
    throw InputError(csv.path, 1,
                     "expected " + std::to_string(expected.size()) + " columns, found " +
                         std::to_string(csv.header.size()));
  }
}

double ParseNumber(const CsvFile& csv, const CsvRow& row, std::size_t column) {
  const std::string_view text = row.fields.at(column);
  double value = 0;
  if (!ParseCsvNumber(text, &value) || !std::isfinite(value)) {
    throw InputError(csv.path, row.line,
                     "column '" + Excerpt(csv.header.at(column)) + "': '" + Excerpt(text) +
                         "' is not a finite number");
  }
  return value;
}

}  // namespace vtol::base
