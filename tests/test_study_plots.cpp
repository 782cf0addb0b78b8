// The figures of a study: the pure builders against synthetic study files written here
// (a histogram's bars count every case, its lines sit at stats.json's mean and mean ± 3 sd,
// the CEP bands at the given radii, the envelope's bands at the nominal plus the
// percentiles, a grid's lines per value of its second key), and on the command line:
// `vtolsim plot DIR` on a small sweep, the sweep's own figures and a merge's, byte for byte.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "base/input_error.h"
#include "helpers.h"
#include "plot/study_distribution_plots.h"
#include "plot/study_envelope_plots.h"
#include "plot/study_files.h"
#include "plot/study_grid_plots.h"
#include "plot/study_plots.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCasesHeader =
    "case,initial.altitude_offset_m,wind.wx_mps,status,terminal.dh_m,terminal.dvx_mps,"
    "terminal.dvz_mps,touchdown.x_m,touchdown.vz_mps,touchdown.vx_mps,touchdown.outcome\n";

// A study directory of `rows` (cases.csv's, after its header) with the statistics given:
// stats.json's mean and sd of terminal.dh_m, and the touchdown CEPs.
struct SyntheticStudy {
  std::string rows;
  std::string spec = "base = \"base.toml\"\nruns = 1\n";
  std::string columns = R"("terminal.dh_m": {"n": 5, "mean": 0.1, "sd": 0.2,
      "mean_minus_3sd": -0.5, "mean_plus_3sd": 0.7})";
  std::string cep = R"({"aim_x_m": 0.0, "cep50_m": null, "cep95_m": null})";
  std::string envelope;  // envelope.csv's text; empty: none
  std::string record_extra;
};

plot::StudyFiles Write(const fs::path& dir, const SyntheticStudy& s, std::uint64_t cases) {
  fs::create_directories(dir);
  WriteFile(dir / "cases.csv", kCasesHeader + s.rows);
  WriteFile(dir / "study.json", "{\"spec_name\": \"mc_test.toml\", \"cases\": " +
                                    std::to_string(cases) + s.record_extra + "}");
  WriteFile(dir / "stats.json", "{\"cases\": " + std::to_string(cases) + ", \"columns\": {" +
                                    s.columns + "}, \"touchdown.cep\": " + s.cep + "}");
  WriteFile(dir / "spec.toml", s.spec);
  if (!s.envelope.empty()) WriteFile(dir / "envelope.csv", s.envelope);
  return plot::ReadStudyFiles(dir);
}

// The vertical lines of a panel (two points at one x), by x.
std::vector<double> VerticalLinesAt(const plot::Panel& p) {
  std::vector<double> xs;
  for (const plot::Series& s : p.series) {
    if (s.x.size() == 2 && s.x[0] == s.x[1] && !s.style.band) xs.push_back(s.x[0]);
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

const plot::Series* Titled(const plot::Panel& p, const std::string& prefix) {
  for (const plot::Series& s : p.series) {
    if (s.title.rfind(prefix, 0) == 0) return &s;
  }
  return nullptr;
}

TEST(StudyPlots, HistogramBarsCountEveryCaseWithTheMeanAndThreeSigmaOfTheStats) {
  TempDir tmp;
  SyntheticStudy s;
  // Five cases with a terminal state, one without (its field empty).
  s.rows =
      "0,1,0,reached-stop,0.1,0,0,,,,\n1,2,0,reached-stop,-0.2,0,0,,,,\n"
      "2,3,0,reached-stop,0.3,0,0,,,,\n3,4,0,reached-stop,0.05,0,0,,,,\n"
      "4,5,0,reached-stop,0.25,0,0,,,,\n5,6,0,crashed,,,,,,,\n";
  const plot::StudyFiles study = Write(tmp.path(), s, 6);
  const auto fig = plot::HistogramFigure(study, plot::TerminalOutputs()[0]);
  ASSERT_TRUE(fig);
  EXPECT_EQ(fig->stem, "hist_terminal_dh");
  EXPECT_EQ(fig->title, "mc\\_test.toml — 6 cases");
  const plot::Panel& p = fig->panels.at(0);
  const plot::Series* bars = Titled(p, "cases per bin");
  ASSERT_TRUE(bars);
  EXPECT_TRUE(bars->style.bars);
  EXPECT_EQ(std::accumulate(bars->y.begin(), bars->y.end(), 0.0), 5.0);
  // The lines are stats.json's, not recomputed from the rows.
  const std::vector<double> lines = VerticalLinesAt(p);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_DOUBLE_EQ(lines[0], 0.1 - 3 * 0.2);
  EXPECT_DOUBLE_EQ(lines[1], 0.1);
  EXPECT_DOUBLE_EQ(lines[2], 0.1 + 3 * 0.2);
  EXPECT_NE(p.title.find("5 of 6 cases"), std::string::npos) << p.title;
  ASSERT_TRUE(p.x.range);
  EXPECT_LT(p.x.range->min, -0.5);  // both 3σ lines inside the frame
  EXPECT_GT(p.x.range->max, 0.7);
  // No case touched down: no histogram of the touchdown.
  EXPECT_FALSE(plot::HistogramFigure(study, plot::TouchdownOutputs()[2]));
}

TEST(StudyPlots, HistogramOfOneRepeatedValueIsOneBar) {
  // The same value twice, and two values apart by rounding alone (gnuplot refuses an axis
  // under 1e-8 as empty).
  for (const auto& [a, b] : {std::pair{"0.5", "0.5"}, {"0.3000000019", "0.3000000022"}}) {
    TempDir tmp;
    SyntheticStudy s;
    s.rows = fmt::format("0,1,0,reached-stop,{},0,0,,,,\n1,2,0,reached-stop,{},0,0,,,,\n", a, b);
    const double mean = (std::stod(a) + std::stod(b)) / 2, sd = std::abs(std::stod(a) - mean);
    s.columns = fmt::format(
        R"("terminal.dh_m": {{"n": 2, "mean": {}, "sd": {}, "mean_minus_3sd": {},
        "mean_plus_3sd": {}}})",
        mean, sd, mean - 3 * sd, mean + 3 * sd);
    const auto fig = plot::HistogramFigure(Write(tmp.path(), s, 2), plot::TerminalOutputs()[0]);
    ASSERT_TRUE(fig);
    const plot::Series* bars = Titled(fig->panels[0], "cases per bin");
    ASSERT_TRUE(bars);
    ASSERT_EQ(bars->y.size(), 1u) << a << ", " << b;
    EXPECT_EQ(bars->y[0], 2.0);
    EXPECT_GT(fig->panels[0].x.range->max - fig->panels[0].x.range->min, 1e-8);
  }
}

TEST(StudyPlots, AScatterOfManyCasesDrawsAnEvenSampleButCorrelatesThemAll) {
  TempDir tmp;
  SyntheticStudy s;
  // 30,000 cases on the line dh = 2 dvz, but for one point far off it, drawn or not.
  for (int i = 0; i < 30000; ++i) {
    const double dvz = (i % 100) * 0.01, dh = i == 1 ? -50.0 : 2 * dvz;
    s.rows += std::to_string(i) + ",0,0,reached-stop," + std::to_string(dh) + ",0," +
              std::to_string(dvz) + ",,,,\n";
  }
  const auto fig = plot::TerminalScatterFigure(Write(tmp.path(), s, 30000));
  ASSERT_TRUE(fig);
  const plot::Panel& p = fig->panels.at(0);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_LE(p.series[0].x.size(), 20001u);
  EXPECT_GT(p.series[0].x.size(), 10000u);  // every 2nd case
  ASSERT_EQ(p.labels.size(), 1u);
  EXPECT_NE(p.labels[0].text.find("30000 cases; "), std::string::npos) << p.labels[0].text;
  EXPECT_NE(p.labels[0].text.find("of them drawn"), std::string::npos) << p.labels[0].text;
  EXPECT_EQ(p.labels[0].text.find("r = +1.000"), std::string::npos) << "r of all the cases";
}

TEST(StudyPlots, TouchdownPointsOverCepBandsAtTheGivenRadii) {
  TempDir tmp;
  SyntheticStudy s;
  s.rows =
      "0,1,0,landed,0,0,0,-0.4,0.3,0.01,landed\n1,2,0,landed,0,0,0,0.2,0.31,0.0,landed\n"
      "2,3,0,hard-landing,0,0,0,1.2,0.9,0.0,hard-landing\n3,4,0,diverged,,,,,,,\n";
  s.columns = R"("touchdown.x_m": {"n": 3, "mean": 0.33, "sd": 0.8})";
  s.cep = R"({"aim_x_m": 0.0, "cep50_m": 0.4, "cep95_m": 1.15})";
  const plot::StudyFiles study = Write(tmp.path(), s, 4);
  ASSERT_TRUE(plot::HasTouchdowns(study));
  const auto fig = plot::TouchdownPointsFigure(study);
  ASSERT_TRUE(fig);
  const plot::Panel& p = fig->panels.at(0);
  const plot::Series* cep95 = Titled(p, "aim ± CEP95");
  const plot::Series* cep50 = Titled(p, "aim ± CEP50");
  ASSERT_TRUE(cep95 && cep50);
  EXPECT_TRUE(cep95->style.band);
  EXPECT_EQ(cep95->x, (std::vector<double>{-1.15, 1.15}));
  EXPECT_EQ(cep50->x, (std::vector<double>{-0.4, 0.4}));
  // The bands span the panel's height.
  EXPECT_EQ(cep50->y[0], p.y.range->min);
  EXPECT_EQ(cep50->y_upper[0], p.y.range->max);
  EXPECT_EQ(VerticalLinesAt(p), (std::vector<double>{0.0}));  // the aim
  const plot::Series* landed = Titled(p, "landed (2)");
  const plot::Series* hard = Titled(p, "hard-landing (1)");
  ASSERT_TRUE(landed && hard);
  EXPECT_EQ(landed->x, (std::vector<double>{-0.4, 0.2}));
  EXPECT_EQ(hard->y, (std::vector<double>{0.9}));
  EXPECT_NE(p.title.find("CEP50"), std::string::npos);
  ASSERT_TRUE(p.x.range);
  EXPECT_GT(p.x.range->max, 1.2);  // every point and band inside the frame
}

TEST(StudyPlots, EnvelopeBandsAreTheNominalPlusTheErrorsPercentiles) {
  TempDir tmp;
  SyntheticStudy s;
  s.rows = "0,1,0,reached-stop,0,0,0,,,,\n";
  std::string header = "x_m,hn_m,vxn_mps,vzn_mps,n";
  std::string row_a = "-3000,250,25,0,1", row_b = "-2000,150,25,2.5,1",
              row_empty = "-1000,80,25,2.5,0";
  for (const char* error : {"dh_m", "dvx_mps", "dvz_mps"}) {
    for (const char* stat :
         {"mean", "sd", "min", "p0.1", "p1", "p5", "p50", "p95", "p99", "p99.9", "max"}) {
      header += std::string(",") + error + "." + stat;
    }
    // At each station p0.1 = -3, p5 = -2, p50 = 0.5, p95 = 2, p99.9 = 3.
    row_a += ",0,1,-4,-3,-2.5,-2,0.5,2,2.5,3,4";
    row_b += ",0,1,-4,-3,-2.5,-2,0.5,2,2.5,3,4";
    row_empty += ",,,,,,,,,,,";
  }
  s.envelope = header + "\n" + row_a + "\n" + row_b + "\n" + row_empty + "\n";
  const plot::StudyFiles study = Write(tmp.path(), s, 1);
  const auto absolute = plot::EnvelopeFigure(study, plot::EnvelopeAbout::kNominal);
  ASSERT_TRUE(absolute);
  EXPECT_EQ(absolute->stem, "envelope");
  ASSERT_EQ(absolute->panels.size(), 3u);
  const plot::Panel& altitude = absolute->panels[0];
  const plot::Series* outer = Titled(altitude, "cases' p0.1 to p99.9");
  const plot::Series* inner = Titled(altitude, "p5 to p95");
  const plot::Series* median = Titled(altitude, "median");
  const plot::Series* nominal = Titled(altitude, "nominal");
  ASSERT_TRUE(outer && inner && median && nominal);
  // The station no case reached is left out.
  EXPECT_EQ(outer->x, (std::vector<double>{-3000, -2000}));
  EXPECT_EQ(outer->y, (std::vector<double>{247, 147}));
  EXPECT_EQ(outer->y_upper, (std::vector<double>{253, 153}));
  EXPECT_EQ(inner->y, (std::vector<double>{248, 148}));
  EXPECT_EQ(median->y, (std::vector<double>{250.5, 150.5}));
  EXPECT_EQ(nominal->y, (std::vector<double>{250, 150}));
  EXPECT_EQ(Titled(absolute->panels[2], "median")->y, (std::vector<double>{0.5, 3.0}));
  const auto errors = plot::EnvelopeFigure(study, plot::EnvelopeAbout::kZero);
  ASSERT_TRUE(errors);
  EXPECT_EQ(errors->stem, "envelope_errors");
  EXPECT_EQ(Titled(errors->panels[1], "p5 to p95")->y_upper, (std::vector<double>{2, 2}));
  EXPECT_FALSE(Titled(errors->panels[1], "nominal"));
  // Without envelope.csv, no envelope.
  fs::remove(tmp.path() / "envelope.csv");
  EXPECT_FALSE(plot::EnvelopeFigure(plot::ReadStudyFiles(tmp.path()), plot::EnvelopeAbout::kZero));
}

TEST(StudyPlots, GridLineForEachValueOfTheSecondKeyThroughTheMeanOfTheRuns) {
  TempDir tmp;
  SyntheticStudy s;
  s.spec =
      "base = \"base.toml\"\nruns = 2\n[vary]\n\"wind.wz_mps\" = { dist = \"normal\", mean = 0, "
      "sd = 1 }\n[grid]\n\"wind.wx_mps\" = { values = [-5, 5] }\n"
      "\"initial.altitude_offset_m\" = { values = [-10, 10] }\n";
  // cases.csv orders the grid keys as the spec (TOML) sorts them: altitude, then wind.
  s.rows =
      "0,-10,-5,reached-stop,1,0,0,,,,\n1,-10,-5,reached-stop,3,0,0,,,,\n"
      "2,-10,5,reached-stop,10,0,0,,,,\n3,-10,5,reached-stop,12,0,0,,,,\n"
      "4,10,-5,reached-stop,5,0,0,,,,\n5,10,-5,crashed,,,,,,,\n"
      "6,10,5,reached-stop,20,0,0,,,,\n7,10,5,reached-stop,30,0,0,,,,\n";
  const plot::StudyFiles study = Write(tmp.path(), s, 8);
  EXPECT_EQ(study.grid_keys,
            (std::vector<std::string>{"initial.altitude_offset_m", "wind.wx_mps"}));
  EXPECT_EQ(study.runs, 2u);
  const auto fig = plot::GridFigure(study, plot::TerminalOutputs(), "grid_terminal");
  ASSERT_TRUE(fig);
  ASSERT_EQ(fig->panels.size(), 3u);
  const plot::Panel& dh = fig->panels[0];
  EXPECT_NE(dh.title.find("mean over 2 runs"), std::string::npos) << dh.title;
  EXPECT_NE(dh.x.label.find("altitude"), std::string::npos);
  ASSERT_EQ(dh.series.size(), 2u);
  EXPECT_EQ(dh.series[0].title, "wind.wx\\_mps = -5 m/s");
  EXPECT_EQ(dh.series[0].x, (std::vector<double>{-10, 10}));
  EXPECT_EQ(dh.series[0].y, (std::vector<double>{2, 5}));  // the crashed case left out
  EXPECT_EQ(dh.series[1].y, (std::vector<double>{11, 25}));
  EXPECT_EQ(fig->legend.size(), 2u);
  // A study without [grid] has no grid figure.
  WriteFile(tmp.path() / "spec.toml", "base = \"base.toml\"\nruns = 8\n");
  EXPECT_FALSE(plot::GridFigure(plot::ReadStudyFiles(tmp.path()), plot::TerminalOutputs(), "g"));
}

TEST(StudyPlots, EachStudyGetsTheFiguresItHasDataFor) {
  TempDir tmp;
  SyntheticStudy s;
  s.rows = "0,1,0,reached-stop,0.1,0,0.2,,,,\n1,2,0,reached-stop,-0.1,0,-0.2,,,,\n";
  std::vector<std::string> stems;
  for (const plot::Figure& f : plot::StudyFigures(Write(tmp.path() / "a", s, 2))) {
    stems.push_back(f.stem);
  }
  EXPECT_EQ(stems, (std::vector<std::string>{"hist_terminal_dh", "hist_terminal_dvx",
                                             "hist_terminal_dvz", "scatter_dh_dvz"}));
  s.rows = "0,1,0,landed,0.1,0,0.2,0.1,0.3,0,landed\n1,2,0,landed,-0.1,0,-0.2,-0.1,0.3,0,landed\n";
  s.columns += R"(, "touchdown.x_m": {"n": 2, "mean": 0.0, "sd": 0.14})";
  stems.clear();
  for (const plot::Figure& f : plot::StudyFigures(Write(tmp.path() / "b", s, 2))) {
    stems.push_back(f.stem);
  }
  for (const char* stem :
       {"hist_touchdown_vz", "hist_touchdown_vx", "hist_touchdown_x", "touchdown_points"}) {
    EXPECT_NE(std::find(stems.begin(), stems.end(), stem), stems.end()) << stem;
  }
}

TEST(StudyPlots, AShardOrAMissingFileIsAnInputError) {
  TempDir tmp;
  SyntheticStudy s;
  s.rows = "0,1,0,reached-stop,0.1,0,0,,,,\n";
  s.record_extra = R"(, "shard": {"index": 2, "count": 4})";
  try {
    Write(tmp.path(), s, 1);
    FAIL() << "a shard was read as a study";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 2/4"), std::string::npos) << e.what();
  }
  s.record_extra.clear();
  Write(tmp.path() / "whole", s, 1);
  fs::remove(tmp.path() / "whole" / "stats.json");
  EXPECT_THROW(plot::ReadStudyFiles(tmp.path() / "whole"), InputError);
}

TEST(StudyPlots, KeyLabelsCarryTheUnitTheirNameEndsIn) {
  EXPECT_EQ(plot::KeyAxisLabel("initial.altitude_offset_m"), "initial.altitude\\_offset\\_m [m]");
  EXPECT_EQ(plot::KeyAxisLabel("wind.wx_shear_per_s"), "wind.wx\\_shear\\_per\\_s [1/s]");
  EXPECT_EQ(plot::KeyAxisLabel("initial.mass_factor"), "initial.mass\\_factor");
  EXPECT_EQ(plot::SignedAtScale(-0.0049, 0.112), "-0.005");
  EXPECT_EQ(plot::MagnitudeAtScale(-0.0357, 0.05), "0.0357");
}

// A sweep of a dozen cases at a coarse step, to start-flare: the histograms, the scatter and
// the envelope.
std::string SmallSweepSpec(const TempDir& tmp) {
  const fs::path spec = tmp.path() / "small.toml";
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") +
                      "\"\nruns = 12\nseed = 5\n[vary]\n\"initial.altitude_offset_m\" = { dist = "
                      "\"normal\", mean = 0.0, sd = 10.0 }\n");
  return spec.string() + " --set sim.dt_s=0.02";
}

bool IsPng(const fs::path& path) {
  return ReadFile(path).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

const std::vector<std::string>& StartFlareStems() {
  static const std::vector<std::string> stems = {"hist_terminal_dh",  "hist_terminal_dvx",
                                                 "hist_terminal_dvz", "scatter_dh_dvz",
                                                 "envelope",          "envelope_errors"};
  return stems;
}

TEST(StudyPlotsCli, PlotOfAStudyDirectoryWritesEveryFigure) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "study";
  const auto sweep =
      RunVtolsim("sweep " + SmallSweepSpec(tmp) + " --no-plots --out " + dir.string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  EXPECT_FALSE(fs::exists(dir / "envelope.png"));  // --no-plots
  const auto r = RunVtolsim("plot " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string& stem : StartFlareStems()) {
    EXPECT_TRUE(IsPng(dir / (stem + ".png"))) << stem;
    const std::string svg = ReadFile(dir / (stem + ".svg"));
    EXPECT_NE(svg.find("small.toml — 12 cases"), std::string::npos) << stem;
  }
  EXPECT_FALSE(fs::exists(dir / "touchdown_points.png"));  // flown to start-flare only
  EXPECT_NE(r.output.find("scatter_dh_dvz"), std::string::npos) << r.output;
}

TEST(StudyPlotsCli, SweepAndTheMergeOfItsShardsDrawTheSameBytes) {
  TempDir tmp;
  const std::string spec = SmallSweepSpec(tmp);
  const fs::path whole = tmp.path() / "whole", merged = tmp.path() / "merged";
  ASSERT_EQ(RunVtolsim("sweep " + spec + " --out " + whole.string()).exit_code, 0);
  std::string shards;
  for (const char* k : {"1", "2"}) {
    const fs::path shard = tmp.path() / (std::string("shard-") + k);
    const auto r = RunVtolsim("sweep " + spec + " --shard " + k + "/2 --out " + shard.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(shard / "envelope.png")) << "a shard is not plotted";
    shards += " " + shard.string();
  }
  const auto m = RunVtolsim("merge " + merged.string() + shards);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  for (const std::string& stem : StartFlareStems()) {
    for (const char* ext : {".png", ".svg"}) {
      ASSERT_TRUE(fs::exists(whole / (stem + ext))) << stem << ext;
      EXPECT_EQ(ReadFile(whole / (stem + ext)), ReadFile(merged / (stem + ext))) << stem << ext;
    }
  }
}

TEST(StudyPlotsCli, SweepWithoutGnuplotStopsBeforeFlying) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "study";
  // vtolsim is run by its full path; gnuplot is looked up on PATH.
  const auto r =
      RunVtolsim("sweep " + SmallSweepSpec(tmp) + " --out " + dir.string(), "PATH=/nonexistent ");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gnuplot"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(RunVtolsim("sweep " + SmallSweepSpec(tmp) + " --no-plots --out " + dir.string(),
                       "PATH=/nonexistent ")
                .exit_code,
            0);
}

}  // namespace
}  // namespace vtol::test
