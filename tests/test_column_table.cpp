// base::ReadColumnTable, the reader of a study's cases.csv and envelope.csv: columns by
// name, its errors with the file and line, and only a regular file read, a line at a time.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <string>

#include "base/column_table.h"
#include "base/input_file.h"
#include "helpers.h"

namespace vtol::test {
namespace {

// The message ReadColumnTable throws for `path`, or "" when it reads it.
std::string ReadError(const std::filesystem::path& path) {
  return InputErrorOf([&] { base::ReadColumnTable(path, {"status"}); });
}

TEST(ColumnTable, NumbersAndTextsByColumnNameEmptyFieldsNaN) {
  TempDir tmp;
  WriteFile(tmp.path() / "t.csv", "case,status,x_m\n0,ok,1.5\n1,failed,\n2,ok,-3");
  const base::ColumnTable t = base::ReadColumnTable(tmp.path() / "t.csv", {"status"});
  EXPECT_EQ(t.rows, 3u);
  EXPECT_EQ(t.Texts("status"), (std::vector<std::string>{"ok", "failed", "ok"}));
  const std::vector<double>& x = t.Numbers("x_m");
  ASSERT_EQ(x.size(), 3u);
  EXPECT_EQ(x[0], 1.5);
  EXPECT_TRUE(std::isnan(x[1]));
  EXPECT_EQ(x[2], -3.0);  // the last line without its newline
  EXPECT_EQ(t.Numbers("case"), (std::vector<double>{0, 1, 2}));
}

TEST(ColumnTable, ErrorsNameTheFileAndTheLine) {
  TempDir tmp;
  WriteFile(tmp.path() / "bad.csv", "case,x_m\n0,1\n1,one\n");
  EXPECT_NE(ReadError(tmp.path() / "bad.csv")
                .find("bad.csv:3: column 'x_m': 'one' is not a finite number"),
            std::string::npos);
  WriteFile(tmp.path() / "short.csv", "case,x_m\n0,1\n1\n");
  EXPECT_NE(ReadError(tmp.path() / "short.csv").find("short.csv:3: 1 fields, the header has 2"),
            std::string::npos);
  WriteFile(tmp.path() / "empty.csv", "");
  EXPECT_NE(ReadError(tmp.path() / "empty.csv").find("empty.csv: empty: no header"),
            std::string::npos);
}

// A line is refused once it passes 1 MiB, before it is held whole; one just under is read.
TEST(ColumnTable, ALineLongerThanAMebibyteIsRefused) {
  TempDir tmp;
  const std::size_t kMax = base::kMaxTableLineBytes;
  WriteFile(tmp.path() / "long.csv", "case,x_m\n0,1\n1," + std::string(kMax, '1') + "\n");
  EXPECT_NE(ReadError(tmp.path() / "long.csv")
                .find("long.csv:3: a line longer than 1048576 bytes: not a table vtolsim wrote"),
            std::string::npos);
  WriteFile(tmp.path() / "fits.csv", "case,x_m\n0,1\n1,1." + std::string(kMax - 4, '0') + "\n");
  EXPECT_EQ(ReadError(tmp.path() / "fits.csv"), "");
}

// A FIFO would block until written to: it is refused, not opened.
TEST(ColumnTable, OnlyARegularFile) {
  TempDir tmp;
  EXPECT_NE(ReadError(tmp.path() / "none.csv")
                .find("none.csv: cannot open the table (No such file or directory)"),
            std::string::npos);
  ASSERT_EQ(::mkfifo((tmp.path() / "fifo.csv").c_str(), 0600), 0);
  EXPECT_NE(ReadError(tmp.path() / "fifo.csv").find("not a regular file"), std::string::npos);
  EXPECT_NE(ReadError(tmp.path()).find("not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace vtol::test
