// A CSV file of our own read back by column (a study's cases.csv, stations.csv,
// envelope.csv): numbers as doubles, NaN for an empty field ("no such output"); the named text
// columns kept as text. Read a line at a time, so the memory is that of the values alone (a
// 100,000-case study's rows, not its text).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace vtol::base {

struct ColumnTable {
  std::filesystem::path path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> numbers;     // by column; empty for a text column
  std::vector<std::vector<std::string>> texts;  // by column; empty for a numeric column
  std::vector<bool> is_text;
  std::size_t rows = 0;

  std::optional<std::size_t> Find(const std::string& name) const;
  // The column's values; throw InputError naming the file and the column when there is none.
  const std::vector<double>& Numbers(const std::string& name) const;
  const std::vector<std::string>& Texts(const std::string& name) const;
};

// Throws InputError naming the file, the line and the column for a field that is not a
// number in a numeric column, or a row with another field count than the header.
// `columns` [first, last), when given, keeps the numbers of those columns alone (the others'
// vectors stay empty), for a file too wide to hold whole.
ColumnTable ReadColumnTable(
    const std::filesystem::path& path, const std::set<std::string>& text_columns,
    std::optional<std::pair<std::size_t, std::size_t>> columns = std::nullopt);

}  // namespace vtol::base
