// vtolsim plot on the command line: each mode writes its files, bad requests are exit code
// 2 with a message, and a missing gnuplot writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

bool IsPng(const fs::path& path) {
  return ReadFile(path).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(PlotCli, RedrawsARunsPlotsFromItsLog) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run12";
  ASSERT_EQ(RunVtolsim("run " + (DataDir() / "scenes/run12-low50.toml").string() + " --out " +
                       run.string())
                .exit_code,
            0);
  const auto r = RunVtolsim("plot " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* stem : {"altitude", "vx", "vz", "approach"}) {
    EXPECT_TRUE(IsPng(run / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(run / (std::string(stem) + ".svg"))) << stem;
  }
  EXPECT_NE(r.output.find("altitude"), std::string::npos) << r.output;
}

TEST(PlotCli, ACompareDirectoryGetsTheComparison) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "cmp";
  const auto c = RunVtolsim("compare " + (DataDir() / "scenes/run10-nominal.toml").string() +
                            " --out " + dir.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto r = RunVtolsim("plot " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(dir / "compare.png"));
  EXPECT_TRUE(fs::exists(dir / "compare.svg"));
}

TEST(PlotCli, TablesAndNominalIntoOut) {
  TempDir tmp;
  const auto r = RunVtolsim("plot --tables --nominal --out " + (tmp.path() / "p").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* stem :
       {"figB1_trim", "figB2_axial_force", "figB3_normal_force", "figB4_pitching_moment",
        "fig5_nominal_trajectory", "fig6_speed_altitude", "fig7_gain_cvx", "fig8_gain_cvz"}) {
    EXPECT_TRUE(IsPng(tmp.path() / "p" / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(tmp.path() / "p" / (std::string(stem) + ".svg"))) << stem;
  }
}

TEST(PlotCli, Table4FromItsJsonWithRunLogs) {
  TempDir tmp;
  ASSERT_EQ(RunVtolsim("run " + (DataDir() / "scenes/run10-nominal.toml").string() + " --out " +
                       (tmp.path() / "runs/run10-nominal").string())
                .exit_code,
            0);
  WriteFile(tmp.path() / "t4.json",
            R"({"runs": [{"run": 10, "scene": "run10-nominal", "status": "reached-stop",
                "report": {"dh_m": 0, "dvx_mps": 0, "dvz_mps": 0},
                "ours": {"dh_m": -0.001, "dvx_mps": 0, "dvz_mps": -0.001}}]})");
  const auto r =
      RunVtolsim("plot --table4 " + (tmp.path() / "t4.json").string() + " --runs " +
                 (tmp.path() / "runs").string() + " --out " + (tmp.path() / "p").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(tmp.path() / "p/table4_errors.png"));
  EXPECT_TRUE(IsPng(tmp.path() / "p/table4_altitude.png"));
}

TEST(PlotCli, MissingGnuplotIsExitTwoAndWritesNothing) {
  TempDir tmp;
  const auto r = RunVtolsim("plot --tables --gnuplot /nonexistent/gnuplot --out " +
                            (tmp.path() / "p").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gnuplot"), std::string::npos) << r.output;
  EXPECT_TRUE(!fs::exists(tmp.path() / "p") || fs::is_empty(tmp.path() / "p"));
}

TEST(PlotCli, BadRequestsAreExitTwo) {
  TempDir tmp;
  for (const std::string& args :
       {std::string("plot"), "plot --runs " + tmp.path().string(),
        "plot " + (tmp.path() / "no-such-run").string(), "plot " + tmp.path().string()}) {
    const auto r = RunVtolsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  }
  WriteFile(tmp.path() / "bad.json", "{\"runs\": 3}");
  const auto r = RunVtolsim("plot --table4 " + (tmp.path() / "bad.json").string() + " --out " +
                            (tmp.path() / "p").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
}

TEST(PlotCli, HelpNamesEveryMode) {
  const auto r = RunVtolsim("plot --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--tables", "--nominal", "--table4", "--runs", "--out", "--gnuplot"}) {
    EXPECT_NE(r.output.find(word), std::string::npos) << word;
  }
}

}  // namespace
}  // namespace vtol::test
