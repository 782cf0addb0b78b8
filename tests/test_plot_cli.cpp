// vtolsim plot on the command line: each mode writes its files, bad requests are exit code
// 2 with a message, and a missing gnuplot writes nothing.
#include <fmt/format.h>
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
  for (const char* stem : {"altitude", "vx", "vz", "approach", "history"}) {
    EXPECT_TRUE(IsPng(run / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(run / (std::string(stem) + ".svg"))) << stem;
  }
  EXPECT_NE(r.output.find("altitude"), std::string::npos) << r.output;
}

TEST(PlotCli, RunDirectoriesWithOutAreOverlaid) {
  TempDir tmp;
  for (const char* scene : {"run10-nominal", "run12-low50"}) {
    ASSERT_EQ(RunVtolsim("run " + (DataDir() / "scenes" / (std::string(scene) + ".toml")).string() +
                         " --no-plots --out " + (tmp.path() / scene).string())
                  .exit_code,
              0);
  }
  const auto r = RunVtolsim("plot " + (tmp.path() / "run10-nominal").string() + " " +
                            (tmp.path() / "run12-low50").string() + " --out " +
                            (tmp.path() / "both").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(tmp.path() / "both/overlay.png"));
  EXPECT_TRUE(IsPng(tmp.path() / "both/overlay_history.png"));
  EXPECT_FALSE(fs::exists(tmp.path() / "run10-nominal/altitude.png")) << "a run was redrawn";
  // A directory that is not a run's: exit 2 naming it, nothing written.
  fs::create_directories(tmp.path() / "empty");
  const auto bad =
      RunVtolsim("plot " + (tmp.path() / "run10-nominal").string() + " " +
                 (tmp.path() / "empty").string() + " --out " + (tmp.path() / "none").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("empty"), std::string::npos) << bad.output;
  EXPECT_TRUE(!fs::exists(tmp.path() / "none") || fs::is_empty(tmp.path() / "none"));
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
  // Figure 5 draws trajectories: no legend there names the gain equation (eq. 14).
  const std::string fig5 = ReadFile(tmp.path() / "p/fig5_nominal_trajectory.svg");
  EXPECT_EQ(fig5.find("eq. 14"), std::string::npos);
  EXPECT_EQ(fig5.find("eqs. 14"), std::string::npos);
  EXPECT_NE(fig5.find("synthesized schedule"), std::string::npos);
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

// TR-64 Table 4's "Run No." and "Figure No." columns, transcribed: the figure of each run.
struct RunFigure {
  int run, figure;
};
constexpr RunFigure kTable4Figures[] = {{10, 9},  {11, 10}, {12, 11}, {13, 12}, {14, 13},
                                        {15, 14}, {16, 15}, {19, 16}, {20, 17}, {21, 18},
                                        {22, 19}, {23, 20}, {24, 21}, {25, 22}, {26, 23}};

// `table4 --plots DIR`: fig09a ... fig23c, each the report's caption over that run's curve
// (its legend names the run), Figure 11's panels in the report's order (11a is V_z), and
// one contact sheet per quantity.
TEST(PlotCli, Table4PlotsAreTheReportsNumberedFigures) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "t4";
  const auto r = RunVtolsim("table4 --jobs 2 --plots " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* sheet : {"table4_altitude", "table4_vx", "table4_vz"}) {
    EXPECT_TRUE(IsPng(dir / (std::string(sheet) + ".png"))) << sheet;
  }
  for (const RunFigure& f : kTable4Figures) {
    for (const char panel : {'a', 'b', 'c'}) {
      const std::string stem = fmt::format("fig{:02d}{}", f.figure, panel);
      ASSERT_TRUE(IsPng(dir / (stem + ".png"))) << stem;
      const std::string svg = ReadFile(dir / (stem + ".svg"));
      // Figure 11 (run 12) is printed c, b, a: altitude last.
      const char* quantity = f.figure == 11 ? (panel == 'a'   ? "Vertical Velocity"
                                               : panel == 'b' ? "Downrange Velocity"
                                                              : "Altitude")
                                            : (panel == 'a'   ? "Altitude"
                                               : panel == 'b' ? "Downrange Velocity"
                                                              : "Vertical Velocity");
      EXPECT_NE(svg.find(fmt::format("Figure {}{}. {} vs Range with", f.figure, panel, quantity)),
                std::string::npos)
          << stem;
      EXPECT_NE(svg.find(fmt::format("run {} (vtolsim)", f.run)), std::string::npos) << stem;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "fig24a.png"));
  EXPECT_FALSE(fs::exists(dir / "fig08a.png"));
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
