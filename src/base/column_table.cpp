#include "base/column_table.h"

#include <cmath>
#include <limits>
#include <string_view>

#include "base/csv.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "base/line_reader.h"

namespace vtol::base {
namespace {

// Our own files: no quoting, a comma between fields.
std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

std::optional<std::size_t> ColumnTable::Find(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) return c;
  }
  return std::nullopt;
}

const std::vector<double>& ColumnTable::Numbers(const std::string& name) const {
  const auto c = Find(name);
  if (!c) throw InputError(path, 0, "no column '" + name + "'");
  return numbers[*c];
}

const std::vector<std::string>& ColumnTable::Texts(const std::string& name) const {
  const auto c = Find(name);
  if (!c) throw InputError(path, 0, "no column '" + name + "'");
  return texts[*c];
}

ColumnTable ReadColumnTable(const std::filesystem::path& path,
                            const std::set<std::string>& text_columns,
                            std::optional<std::pair<std::size_t, std::size_t>> columns) {
  // Opened, then checked: what is read is the regular file that was checked (base/input_file.h).
  const InputFile file = OpenInputFile(path, "table", kMaxTableFileBytes);
  LineReader lines(file.get(), path, "table", kMaxTableLineBytes);
  std::string_view line;
  if (!lines.Next(&line)) throw InputError(path, 0, "empty: no header");
  ColumnTable t;
  t.path = path;
  for (const std::string_view name : Split(line)) t.names.emplace_back(name);
  t.numbers.resize(t.names.size());
  t.texts.resize(t.names.size());
  t.is_text.resize(t.names.size());
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    t.is_text[c] = text_columns.count(t.names[c]) > 0;
  }
  while (lines.Next(&line)) {
    const int line_number = lines.number();
    const std::vector<std::string_view> fields = Split(line);
    if (fields.size() != t.names.size()) {
      throw InputError(path, line_number,
                       std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(t.names.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (columns && (c < columns->first || c >= columns->second)) continue;
      if (t.is_text[c]) {
        t.texts[c].emplace_back(fields[c]);
        continue;
      }
      if (fields[c].empty()) {
        t.numbers[c].push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      double v = 0;
      if (!ParseCsvNumber(fields[c], &v) || !std::isfinite(v)) {
        throw InputError(path, line_number,
                         "column '" + Excerpt(t.names[c]) + "': '" + Excerpt(fields[c]) +
                             "' is not a finite number");
      }
      t.numbers[c].push_back(v);
    }
    ++t.rows;
  }
  return t;
}

}  // namespace vtol::base
