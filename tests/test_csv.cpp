// The one CSV reader (base/csv.h) that the tables, the plots and the renderer share: what a
// field is, and that every error names the file, the line and the column.
#include <gtest/gtest.h>

#include <cmath>

#include "base/csv.h"
#include "base/input_error.h"
#include "base/log_schema.h"
#include "helpers.h"

namespace vtol::test {
namespace {

TEST(Csv, FieldsAreTrimmedUnquotedAndBlankLinesSkipped) {
  TempDir tmp;
  WriteFile(tmp.path() / "a.csv", "\n name , \"unit\"\r\n\n  x ,\"m\" ,\r\n+1.5e1, -2,\n");
  // The header's two fields; a trailing comma makes an empty third field.
  EXPECT_NE(InputErrorOf([&] {
              base::ReadCsv(tmp.path() / "a.csv", "test file");
            }).find("a.csv:4: expected 2 fields, found 3"),
            std::string::npos);
  WriteFile(tmp.path() / "b.csv", "\n name , \"unit\"\r\n\n  x ,\"m\" \r\n+1.5e1, -2\n");
  const base::CsvFile csv = base::ReadCsv(tmp.path() / "b.csv", "test file");
  EXPECT_EQ(csv.header, (std::vector<std::string_view>{"name", "unit"}));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.rows[0].line, 4);
  EXPECT_EQ(csv.rows[0].fields, (std::vector<std::string_view>{"x", "m"}));
  EXPECT_EQ(base::ParseNumber(csv, csv.rows[1], 0), 15.0);
  EXPECT_EQ(base::ParseNumber(csv, csv.rows[1], 1), -2.0);
  EXPECT_EQ(csv.FindColumn("unit"), 1u);
  EXPECT_FALSE(csv.FindColumn("value"));
  // The fields view the file's text, which copies and moves keep alive.
  const base::CsvFile copy = csv;
  const base::CsvFile moved = std::move(copy);
  EXPECT_EQ(moved.rows[0].fields[0], "x");
}

TEST(Csv, NumbersAreFinite) {
  TempDir tmp;
  WriteFile(tmp.path() / "n.csv", "a,b\nnan,inf\n1e999,0x10\n");
  const base::CsvFile csv = base::ReadCsv(tmp.path() / "n.csv", "test file");
  EXPECT_NE(InputErrorOf([&] {
              base::ParseNumber(csv, csv.rows[0], 1);
            }).find("n.csv:2: column 'b': 'inf' is not a finite number"),
            std::string::npos);
  // Out of range and hexadecimal are not numbers of a table or a log.
  EXPECT_NE(InputErrorOf([&] {
              base::ParseNumber(csv, csv.rows[1], 0);
            }).find("n.csv:3: column 'a': '1e999' is not a finite number"),
            std::string::npos);
  // The parsing alone, for readers that decide on non-finite numbers themselves.
  double value = 0;
  EXPECT_TRUE(base::ParseCsvNumber("nan", &value) && std::isnan(value));
  EXPECT_TRUE(base::ParseCsvNumber("-inf", &value) && std::isinf(value));
  EXPECT_TRUE(base::ParseCsvNumber("+1.5e1", &value) && value == 15.0);
  for (const char* text : {"1e999", "0x10", "", "+", "1.5 m", "1,5"}) {
    EXPECT_FALSE(base::ParseCsvNumber(text, &value)) << text;
  }
}

TEST(Csv, MessagesQuoteAnExcerptOfALongField) {
  TempDir tmp;
  WriteFile(tmp.path() / "long.csv", "a\n" + std::string(5'000'000, '7') + "x\n");
  const base::CsvFile csv = base::ReadCsv(tmp.path() / "long.csv", "test file");
  const std::string message = InputErrorOf([&] { base::ParseNumber(csv, csv.rows[0], 0); });
  EXPECT_NE(message.find("long.csv:2: column 'a': '" + std::string(80, '7') +
                         "... (5000001 bytes)' is not a finite number"),
            std::string::npos)
      << message.substr(0, 200);
  EXPECT_LT(message.size(), 200u);
}

TEST(Csv, EmptyAndMissingFilesNameThemselves) {
  TempDir tmp;
  EXPECT_NE(InputErrorOf([&] {
              base::ReadCsv(tmp.path() / "none.csv", "table file");
            }).find("none.csv: cannot open the table file (No such file or directory)"),
            std::string::npos);
  WriteFile(tmp.path() / "empty.csv", " \n\n");
  EXPECT_NE(InputErrorOf([&] {
              base::ReadCsv(tmp.path() / "empty.csv", "run log");
            }).find("empty.csv: the run log is empty (no header line)"),
            std::string::npos);
  WriteFile(tmp.path() / "header.csv", "a,b\n");
  EXPECT_NE(InputErrorOf([&] {
              base::ReadCsv(tmp.path() / "header.csv", "table file");
            }).find("header.csv: the table file has a header but no rows"),
            std::string::npos);
  EXPECT_TRUE(
      base::ReadCsv(tmp.path() / "header.csv", "run log", base::CsvRows::kMayBeNone).rows.empty());
}

TEST(LogSchema, ColumnsInTheFilesOrderWithThePhaseLast) {
  ASSERT_EQ(base::kLogColumns.size(), 31u);
  EXPECT_EQ(base::kLogColumns.front(), "t_s");
  EXPECT_EQ(base::log_column::gear_load_N, "gear_load_N");
  EXPECT_EQ(base::kLogColumns.back(), base::log_column::phase);
}

}  // namespace
}  // namespace vtol::test
