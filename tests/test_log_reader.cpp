// One reader of log.csv for `plot` and `render` (base/log_reader.h, docs/OUTPUTS.md): the
// same log is accepted or refused by both, with the same message naming the line and the
// column.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "base/log_reader.h"
#include "helpers.h"
#include "plot/run_log.h"
#include "sim/scene.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

std::string Joined(const std::vector<std::string>& parts, char separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text += separator;
    text += parts[i];
  }
  return text;
}

// log.csv with field `column` of line `line` (1-based, the header is line 1) set to `value`.
std::string WithField(const std::string& log, int line, const std::string& column,
                      const std::string& value) {
  std::vector<std::string> lines = Lines(log);
  const std::vector<std::string> header = Fields(lines[0]);
  std::vector<std::string> fields = Fields(lines[static_cast<std::size_t>(line - 1)]);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == column) fields[c] = value;
  }
  lines[static_cast<std::size_t>(line - 1)] = Joined(fields, ',');
  return Joined(lines, '\n') + "\n";
}

std::string FieldOf(const std::string& log, int line, const std::string& column) {
  const std::vector<std::string> lines = Lines(log);
  const std::vector<std::string> header = Fields(lines[0]);
  const std::vector<std::string> fields = Fields(lines[static_cast<std::size_t>(line - 1)]);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == column) return fields[c];
  }
  return "";
}

TEST(LogReader, PlotAndRenderRefuseTheSameLogsWithTheSameMessage) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run";
  ASSERT_EQ(RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --out " + run.string() +
                       " --no-plots --log-every 200")
                .exit_code,
            0);
  const std::string good = ReadFile(run / "log.csv");
  std::string short_row = good;
  {
    std::vector<std::string> lines = Lines(good);
    lines[5] = lines[5].substr(0, lines[5].rfind(','));  // line 6 loses its last field
    short_row = Joined(lines, '\n') + "\n";
  }
  struct Case {
    std::string what, log, message;
  };
  const std::vector<Case> cases = {
      // q_dps is a column render does not draw; plot used to keep nan and inf.
      {"nan in q_dps", WithField(good, 5, "q_dps", "nan"),
       "log.csv:5: column 'q_dps': 'nan' is not a finite number"},
      {"inf in x_m", WithField(good, 7, "x_m", "inf"),
       "log.csv:7: column 'x_m': 'inf' is not a finite number"},
      {"-inf in mass_kg", WithField(good, 3, "mass_kg", "-inf"),
       "log.csv:3: column 'mass_kg': '-inf' is not a finite number"},
      {"time standing still", WithField(good, 9, "t_s", FieldOf(good, 8, "t_s")),
       "log.csv:9: t_s = " + FieldOf(good, 8, "t_s") + " does not come after"},
      {"a short row", short_row, "log.csv:6: expected 31 fields, found 30"},
  };
  // Each case in a copy of the run, so that what one drew cannot pass for another's.
  int n = 0;
  const auto plot_and_render = [&](const std::string& log) {
    const fs::path dir = tmp.path() / ("case" + std::to_string(++n));
    fs::copy(run, dir);
    WriteFile(dir / "log.csv", log);
    const fs::path frames = tmp.path() / ("frames" + std::to_string(n));
    return std::make_tuple(dir, frames, RunVtolsim("plot " + dir.string()),
                           RunVtolsim("render " + dir.string() + " -q --width 64 --height 36 " +
                                      "--end-x -3400 --frames " + frames.string()));
  };
  for (const Case& c : cases) {
    const auto [dir, frames, plotted, rendered] = plot_and_render(c.log);
    EXPECT_EQ(plotted.exit_code, 2) << c.what << ": " << plotted.output;
    EXPECT_NE(plotted.output.find(c.message), std::string::npos)
        << c.what << ": " << plotted.output;
    EXPECT_FALSE(fs::exists(dir / "altitude.png")) << c.what << ": plot drew from a bad log";
    EXPECT_EQ(rendered.exit_code, 2) << c.what << ": " << rendered.output;
    EXPECT_NE(rendered.output.find(c.message), std::string::npos)
        << c.what << ": " << rendered.output;
    EXPECT_FALSE(fs::exists(frames)) << c.what << ": render drew from a bad log";
  }
  // The log as the run wrote it reads in both.
  const auto [dir, frames, plotted, rendered] = plot_and_render(good);
  EXPECT_EQ(plotted.exit_code, 0) << plotted.output;
  EXPECT_TRUE(fs::exists(dir / "altitude.png"));
  EXPECT_EQ(rendered.exit_code, 0) << rendered.output;
  EXPECT_TRUE(fs::exists(frames / "frame_000000.png"));
}

TEST(LogReader, ALogOfMoreRowsThanARunMayWriteIsRefused) {
  TempDir tmp;
  // A run takes at most 4e6 steps (sim::kMaxLogRows) and logs its first state too, and one
  // step more where max_time_s / dt_s rounds up: 4,000,002 rows is the most it writes.
  const auto write = [&](std::size_t rows) {
    std::string text = "t_s,x_m\n";
    text.reserve(rows * 12);
    for (std::size_t i = 0; i < rows; ++i) text.append(std::to_string(i)).append(",0\n");
    WriteFile(tmp.path() / "log.csv", text);
  };
  write(4'000'002);
  EXPECT_EQ(plot::RunLog::Read(tmp.path() / "log.csv").rows(), 4'000'002u);
  write(4'000'003);
  const std::string refused = InputErrorOf([&] { plot::RunLog::Read(tmp.path() / "log.csv"); });
  EXPECT_NE(refused.find("log.csv:4000004: more than 4000002 data rows"), std::string::npos)
      << refused;
  EXPECT_NE(refused.find("--log-every"), std::string::npos) << refused;  // what to change
}

// Every log a run may write reads back: a run's steps are capped at sim::kMaxLogRows, and it
// logs its first state too and may take one step more where max_time_s / dt_s rounds up.
static_assert(static_cast<double>(base::kMaxLogRows) == sim::kMaxLogRows + 2);

std::string ReadError(const fs::path& path, std::size_t max_rows = base::kMaxLogRows) {
  return InputErrorOf([&] { base::ReadLog(path, max_rows); });
}

TEST(LogReader, ColumnsOfNumbersByNameAndThePhaseAsText) {
  TempDir tmp;
  // Blank lines skipped, fields trimmed and unquoted (a log edited in a spreadsheet), a
  // column the reader does not know read as the others, CRLF line ends, no final newline.
  WriteFile(tmp.path() / "log.csv",
            "\n t_s , x_m,\"phase\",new_col\r\n0,-3500,level,1\r\n\n0.5, +2.5e1 ,glide,2");
  const base::LogColumns log = base::ReadLog(tmp.path());  // a run directory: its log.csv
  EXPECT_EQ(log.path, tmp.path() / "log.csv");
  EXPECT_EQ(log.rows, 2u);
  EXPECT_EQ(log.names, (std::vector<std::string>{"t_s", "x_m", "new_col"}));
  EXPECT_EQ(log.Column("x_m"), (std::vector<double>{-3500, 25}));
  EXPECT_EQ(log.Column("new_col")[1], 2);
  EXPECT_EQ(log.phase, (std::vector<std::string>{"level", "glide"}));
  EXPECT_FALSE(log.Find("phase"));
  EXPECT_NE(InputErrorOf([&] { log.Column("h_m"); }).find("log.csv: no column 'h_m'"),
            std::string::npos);
  // A header alone is a log of no rows (a run that stopped at once); no phase, none kept.
  WriteFile(tmp.path() / "none.csv", "t_s,x_m\n");
  const base::LogColumns none = base::ReadLog(tmp.path() / "none.csv");
  EXPECT_EQ(none.rows, 0u);
  EXPECT_TRUE(none.Column("t_s").empty());
  EXPECT_TRUE(none.phase.empty());
}

TEST(LogReader, TheHeaderNamesItsColumnsOnceEachWithTheTime) {
  TempDir tmp;
  const auto error_of = [&](const std::string& text) {
    WriteFile(tmp.path() / "log.csv", text);
    return ReadError(tmp.path() / "log.csv");
  };
  EXPECT_NE(error_of("").find("log.csv: the run log is empty (no header line)"), std::string::npos);
  EXPECT_NE(error_of(" \n\n").find("the run log is empty"), std::string::npos);
  EXPECT_NE(error_of("0,-3500\n1,-3490\n").find("log.csv:1: the header has no column 't_s'"),
            std::string::npos);
  EXPECT_NE(error_of("t_s,x_m,x_m\n0,1,2\n").find("log.csv:1: column 'x_m' appears twice"),
            std::string::npos);
  EXPECT_NE(error_of("t_s,,x_m\n0,1,2\n").find("log.csv:1: column 2 of the header has no name"),
            std::string::npos);
  EXPECT_NE(error_of("\n\nx_m\n1\n").find("log.csv:3: the header has no column 't_s'"),
            std::string::npos);
  // Columns and rows together bound what a log holds: a header of 65 columns is refused.
  std::string wide = "t_s";
  for (int c = 1; c < 64; ++c) wide += ",c" + std::to_string(c);
  EXPECT_EQ(error_of(wide + "\n"), "");
  EXPECT_NE(error_of(wide + ",c64\n")
                .find("log.csv:1: the header has 65 columns, more than the 64 a log may have "
                      "(vtolsim writes 31)"),
            std::string::npos);
}

TEST(LogReader, RowsOfFiniteNumbersInIncreasingTime) {
  TempDir tmp;
  const auto error_of = [&](const std::string& rows) {
    WriteFile(tmp.path() / "log.csv", "t_s,x_m,phase\n" + rows);
    return ReadError(tmp.path() / "log.csv");
  };
  EXPECT_EQ(error_of("0,1,level\n1,2,level\n"), "");
  EXPECT_NE(error_of("0,1,level\n1,2\n").find("log.csv:3: expected 3 fields, found 2"),
            std::string::npos);
  EXPECT_NE(error_of("0,1,level\n1,2,level,\n").find("log.csv:3: expected 3 fields, found 4"),
            std::string::npos);
  for (const char* bad : {"nan", "-nan", "inf", "-inf", "1e999", "0x10", "", "1 m", "level"}) {
    EXPECT_NE(
        error_of("0,1,level\n1," + std::string(bad) + ",level\n")
            .find("log.csv:3: column 'x_m': '" + std::string(bad) + "' is not a finite number"),
        std::string::npos)
        << bad;
  }
  EXPECT_NE(error_of("nan,1,level\n").find("log.csv:2: column 't_s': 'nan'"), std::string::npos);
  EXPECT_NE(error_of("0,1,a\n2,1,b\n1.5,1,c\n")
                .find("log.csv:4: t_s = 1.5 does not come after the row before's 2"),
            std::string::npos);
  EXPECT_NE(error_of("0,1,a\n0,1,b\n").find("log.csv:3: t_s = 0 does not come after"),
            std::string::npos);
  // A phase is a short label, so that 4 million of them stay small.
  EXPECT_EQ(error_of("0,1," + std::string(64, 'p') + "\n"), "");
  EXPECT_NE(
      error_of("0,1," + std::string(65, 'p') + "\n")
          .find("log.csv:2: phase '" + std::string(65, 'p') + "' is longer than 64 characters"),
      std::string::npos);
  // A message quotes an excerpt of a long field, not the field.
  const std::string long_field = error_of("0," + std::string(50'000, '9') + "x,level\n");
  EXPECT_NE(long_field.find("'" + std::string(80, '9') + "... (50001 bytes)'"), std::string::npos);
  EXPECT_LT(long_field.size(), 300u);
}

TEST(LogReader, AtMostItsCapOfRowsAndOfBytesALine) {
  TempDir tmp;
  WriteFile(tmp.path() / "log.csv", "t_s,x_m\n0,1\n1,1\n\n2,1\n3,1\n");
  EXPECT_EQ(base::ReadLog(tmp.path() / "log.csv", 4).rows, 4u);
  const std::string refused = ReadError(tmp.path() / "log.csv", 3);
  EXPECT_NE(refused.find("log.csv:6: more than 3 data rows, the most a log may have"),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("vtolsim run --log-every N"), std::string::npos) << refused;
  // A line is refused once it passes the cap, before it is held whole: a file of one endless
  // line is not read into memory.
  WriteFile(tmp.path() / "long.csv",
            "t_s,x_m\n0,1\n1," + std::string(base::kMaxLogLineBytes, '1') + "\n");
  EXPECT_NE(ReadError(tmp.path() / "long.csv")
                .find("long.csv:3: a line longer than 65536 bytes: not a run log vtolsim wrote"),
            std::string::npos);
  WriteFile(tmp.path() / "fits.csv",
            "t_s,x_m\n0,1\n1,1." + std::string(base::kMaxLogLineBytes - 4, '0') + "\n");
  EXPECT_EQ(ReadError(tmp.path() / "fits.csv"), "");
}

TEST(LogReader, OnlyARegularFile) {
  TempDir tmp;
  EXPECT_NE(ReadError(tmp.path() / "none.csv")
                .find("none.csv: cannot open the run log (No such file or directory)"),
            std::string::npos);
  EXPECT_NE(ReadError(tmp.path()).find("log.csv: cannot open the run log"), std::string::npos);
  // A FIFO would block until written to, a device would never end: neither is opened.
  ASSERT_EQ(::mkfifo((tmp.path() / "fifo.csv").c_str(), 0600), 0);
  EXPECT_NE(ReadError(tmp.path() / "fifo.csv")
                .find("fifo.csv: the run log is a FIFO (named pipe), not a regular file"),
            std::string::npos);
  EXPECT_NE(ReadError("/dev/zero").find("/dev/zero: the run log is a device, not a regular file"),
            std::string::npos);
}

}  // namespace
}  // namespace vtol::test
