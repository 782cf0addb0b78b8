// Plots: every kind of figure drawn headless by gnuplot, then checked as files: a PNG of
// the requested size whose decoded pixels show our curve and the nominal (not a blank
// canvas), and an SVG of the requested size with drawn paths. And the pieces without
// gnuplot: the script, the log reader, the all-or-nothing writer.
#include <gtest/gtest.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <fmt/format.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "base/input_error.h"
#include "helpers.h"
#include "io/run_outputs.h"
#include "plot/compare_plots.h"
#include "plot/gnuplot_script.h"
#include "plot/nominal_plots.h"
#include "plot/overlay_plots.h"
#include "plot/run_plots.h"
#include "plot/table4_plots.h"
#include "plot/time_history_plots.h"
#include "plot/trim_plots.h"
#include "plot/write_figures.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
};
constexpr Rgb kOursBlue{0x1f, 0x5f, 0xa8};  // plot::OursStyle()
constexpr Rgb kBlack{0, 0, 0};              // plot::NominalStyle()

std::uint32_t BigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

struct Decoded {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;
};

// Checks the PNG signature and IHDR, then decodes it.
Decoded CheckPng(const fs::path& path, int width, int height) {
  const std::string bytes = ReadFile(path);
  EXPECT_GT(bytes.size(), 33u) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_EQ(bytes.substr(12, 4), "IHDR") << path;
  EXPECT_EQ(BigEndian32(bytes, 16), static_cast<std::uint32_t>(width)) << path;
  EXPECT_EQ(BigEndian32(bytes, 20), static_cast<std::uint32_t>(height)) << path;
  Decoded d;
  int channels = 0;
  unsigned char* data =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                            static_cast<int>(bytes.size()), &d.width, &d.height, &channels, 3);
  EXPECT_NE(data, nullptr) << path << ": " << stbi_failure_reason();
  if (!data) return d;
  for (int i = 0; i < d.width * d.height; ++i) {
    d.pixels.push_back({data[3 * i], data[3 * i + 1], data[3 * i + 2]});
  }
  stbi_image_free(data);
  return d;
}

int CountNear(const Decoded& d, Rgb c, int tolerance = 24) {
  int n = 0;
  for (const Rgb& p : d.pixels) {
    if (std::abs(p.r - c.r) <= tolerance && std::abs(p.g - c.g) <= tolerance &&
        std::abs(p.b - c.b) <= tolerance) {
      ++n;
    }
  }
  return n;
}

// Not a blank canvas: many colours (antialiased text and lines), and a fair share of
// pixels that are not the white background.
void ExpectDrawn(const Decoded& d, const fs::path& path) {
  std::set<int> colours;
  int ink = 0;
  for (const Rgb& p : d.pixels) {
    colours.insert((p.r << 16) | (p.g << 8) | p.b);
    if (p.r < 200 || p.g < 200 || p.b < 200) ++ink;
  }
  EXPECT_GT(colours.size(), 30u) << path;
  EXPECT_GT(ink, static_cast<int>(d.pixels.size()) / 300) << path;
}

// An SVG of the requested size with drawn paths and the text we put in it.
void CheckSvg(const fs::path& path, int width, int height, const std::string& must_contain) {
  const std::string svg = ReadFile(path);
  ASSERT_FALSE(svg.empty()) << path;
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << path;
  const std::size_t open = svg.find("<svg");
  ASSERT_NE(open, std::string::npos) << path;
  const std::string tag = svg.substr(open, svg.find('>', open) - open);
  EXPECT_NE(tag.find("width=\"" + std::to_string(width) + "\""), std::string::npos) << tag;
  EXPECT_NE(tag.find("height=\"" + std::to_string(height) + "\""), std::string::npos) << tag;
  EXPECT_NE(svg.find("</svg>", svg.size() - 16), std::string::npos) << path << ": not closed";
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos;
       at = svg.find("<path", at + 1)) {
    ++paths;
  }
  EXPECT_GT(paths, 20u) << path;
  EXPECT_NE(svg.find(must_contain), std::string::npos) << path << " lacks '" << must_contain << "'";
}

// Every file a figure list promises, checked at its size.
void CheckFigures(const std::vector<plot::Figure>& figures, const fs::path& dir,
                  const std::string& svg_text) {
  for (const plot::Figure& f : figures) {
    const Decoded d = CheckPng(dir / (f.stem + ".png"), f.width_px, f.height_px);
    ExpectDrawn(d, dir / (f.stem + ".png"));
    CheckSvg(dir / (f.stem + ".svg"), f.width_px, f.height_px, svg_text);
  }
}

void ExpectNoHiddenFiles(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "left behind: " << e.path();
  }
}

fs::path WriteRun(const fs::path& dir, const std::string& scene_file) {
  const sim::SceneDef scene = LoadSceneNamed(scene_file);
  const sim::RunResult result = sim::RunScene(Model(), scene);
  io::WriteRunFiles(dir, Model(), scene, result, 1, io::MakeProvenance(Model(), DataDir(), scene));
  return dir;
}

TEST(Plot, RunFiguresShowOursAndTheNominal) {
  TempDir tmp;
  const fs::path run = WriteRun(tmp.path() / "run11", "run11-high50.toml");
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<fs::path> files = plot::WriteRunPlots(run, run, Model().schedule);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("run_plots_ms", static_cast<int>(seconds * 1000));
  EXPECT_LT(seconds, 5.0);  // ~0.5 s on two cores; the bound only catches a pathology
  EXPECT_EQ(files.size(), 10u);
  auto figures = plot::RunFigures(plot::RunLog::Read(run / "log.csv"),
                                  plot::ReadRunInfo(run / "summary.json"), Model().schedule);
  ASSERT_EQ(figures.back().stem, "history");
  CheckFigures({figures.back()}, run, "time histories");
  figures.pop_back();
  CheckFigures(figures, run, "nominal (Table 3)");
  for (const char* stem : {"altitude", "vx", "vz", "approach"}) {
    const Decoded d = CheckPng(run / (std::string(stem) + ".png"), 960,
                               std::string(stem) == "approach" ? 1280 : 640);
    EXPECT_GT(CountNear(d, kOursBlue), 300) << stem << ": our curve is missing";
    EXPECT_GT(CountNear(d, kBlack, 40), 300) << stem << ": the nominal is missing";
  }
  EXPECT_NE(ReadFile(run / "altitude.svg").find("run 11 (vtolsim)"), std::string::npos);
  ExpectNoHiddenFiles(run);
}

// The panel of `fig` whose title starts with `name`.
const plot::Panel& PanelNamed(const plot::Figure& fig, const std::string& name) {
  for (const plot::Panel& p : fig.panels) {
    if (p.title.rfind(name, 0) == 0) return p;
  }
  ADD_FAILURE() << fig.stem << " has no panel " << name;
  return fig.panels.front();
}

const plot::Figure& FigureNamed(const std::vector<plot::Figure>& figures, const std::string& stem) {
  for (const plot::Figure& f : figures) {
    if (f.stem == stem) return f;
  }
  ADD_FAILURE() << "no figure " << stem;
  return figures.front();
}

// Run 24 (updraft, Figure 21): the collective sits on its 0 cm stop for most of the glide.
// The history figure draws the region beyond the vehicle's travel (Model(), from
// vehicles/yhc-1a.toml) as a band, and the dc trace reaches its edge for as long as the log
// and the summary say.
TEST(Plot, TimeHistoryBandsAtTheVehiclesLimits) {
  TempDir tmp;
  const fs::path run = WriteRun(tmp.path() / "run24", "run24-updraft5.toml");
  const std::vector<fs::path> files = plot::WriteRunPlots(run, run, Model().schedule);
  EXPECT_EQ(files.size(), 10u);
  plot::RunInfo info = plot::ReadRunInfo(run / "summary.json");
  info.limits = plot::ReadRunLimits(run / "scene.toml");
  const plot::RunLog log = plot::RunLog::Read(run / "log.csv");
  const auto figures = plot::RunFigures(log, info, Model().schedule);
  const plot::Figure& history = FigureNamed(figures, "history");
  CheckFigures({history}, run, "time histories");
  const fcs::ControlLimits& travel = Model().limits;
  const plot::Panel& dc = PanelNamed(history, "Collective");
  const plot::Series* band_below = nullptr;
  const plot::Series* trace = nullptr;
  for (const plot::Series& s : dc.series) {
    if (s.style.band && s.y_upper.front() == travel.dc_min_cm) band_below = &s;
    if (!s.style.band) trace = &s;
  }
  ASSERT_NE(band_below, nullptr) << "no band below the collective's min travel";
  ASSERT_NE(trace, nullptr);
  EXPECT_LE(band_below->y.front(), dc.y.range->min);  // from the axis to the stop
  EXPECT_NEAR(*std::min_element(trace->y.begin(), trace->y.end()), travel.dc_min_cm, 1e-9);
  // The log's own count of the time on the stop, and the summary's.
  const auto& t = log.Column("t_s");
  const auto& dc_cm = log.Column("dc_cm");
  double on_stop_s = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (dc_cm[i] <= travel.dc_min_cm) on_stop_s += t[i + 1] - t[i];
  }
  const double summary_s =
      nlohmann::json::parse(ReadFile(run / "summary.json"))["limits"]["collective_min_s"];
  EXPECT_GT(on_stop_s, 60.0);
  EXPECT_NEAR(on_stop_s, summary_s, 0.05);
  EXPECT_NEAR(plot::SecondsAtLimit(t, dc_cm, travel.dc_min_cm, true), on_stop_s, 1e-9);
  EXPECT_NE(dc.title.find(fmt::format("for {:.1f} s", on_stop_s)), std::string::npos) << dc.title;
  // The stick's band above and below; the stick never reaches them in this run.
  const plot::Panel& de = PanelNamed(history, "Longitudinal");
  int de_bands = 0;
  for (const plot::Series& s : de.series) {
    if (s.style.band) {
      ++de_bands;
      EXPECT_TRUE(s.y_upper.front() == travel.de_min_cm || s.y.front() == travel.de_max_cm);
    }
  }
  EXPECT_EQ(de_bands, 2);
  // What gnuplot is given: the bands filled, the collective's at 0 cm.
  const std::string script = plot::GnuplotScript({{&history, "h.png", "h.svg"}});
  EXPECT_NE(script.find("with filledcurves fc rgb \"" + std::string(plot::kLimitBandColor)),
            std::string::npos);
  const Decoded png = CheckPng(run / "history.png", history.width_px, history.height_px);
  EXPECT_GT(CountNear(png, {0xf3, 0xc9, 0xc4}, 6), 5000) << "the bands are not drawn";
}

std::size_t Occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// Three runs on one set of axes: each named once in each figure's legend, by the scene its
// summary.json names, and each drawn in its own colour.
TEST(Plot, OverlayOneLegendEntryPerRun) {
  TempDir tmp;
  const std::vector<fs::path> dirs = {WriteRun(tmp.path() / "a", "run11-high50.toml"),
                                      WriteRun(tmp.path() / "b", "run12-low50.toml"),
                                      WriteRun(tmp.path() / "c", "run13-slow10.toml")};
  const fs::path out = tmp.path() / "overlay";
  EXPECT_EQ(plot::WriteOverlayPlots(dirs, out).size(), 4u);
  for (const char* stem : {"overlay", "overlay_history"}) {
    const std::string svg = ReadFile(out / (std::string(stem) + ".svg"));
    for (const fs::path& dir : dirs) {
      const std::string scene =
          nlohmann::json::parse(ReadFile(dir / "summary.json"))["scene"].get<std::string>();
      // gnuplot's SVG names a legend entry's text once, in a <tspan>.
      EXPECT_EQ(Occurrences(svg, ">" + scene + "</tspan>"), 1u) << stem << ": " << scene;
    }
  }
  // The nominal all three flew, once; the second run in the second colour.
  EXPECT_EQ(Occurrences(ReadFile(out / "overlay.svg"), ">nominal (Table 3)</tspan>"), 1u);
  const Decoded d = CheckPng(out / "overlay.png", 1000, 1260);
  EXPECT_GT(CountNear(d, kOursBlue), 300);
  EXPECT_GT(CountNear(d, {0xd5, 0x5e, 0x00}), 300) << "the second run is missing";
  // The three flew the same vehicle: its sticks' travel is drawn once, as bands.
  EXPECT_NE(ReadFile(out / "overlay_history.svg").find("beyond the control travel"),
            std::string::npos);
  EXPECT_GT(CountNear(CheckPng(out / "overlay_history.png", 1400, 1660), {0xf3, 0xc9, 0xc4}, 6),
            5000);
  ExpectNoHiddenFiles(out);
  // Not a run directory: named, nothing written.
  WriteFile(tmp.path() / "cmp/compare.csv", "x_m,h_rigid_m\n1,2\n");
  EXPECT_THROW(plot::WriteOverlayPlots({dirs[0], tmp.path() / "cmp"}, tmp.path() / "o2"),
               InputError);
  EXPECT_FALSE(fs::exists(tmp.path() / "o2/overlay.png"));
}

// A landing: the schedule (Table 3) ends at start-flare, x = -600 m. Past it the altitude
// figure draws the nominal the run flew (the log's xn_m, hn_m: flare, hover, descent), not
// Table 3's last point held flat to x = 0; the velocity figures stop their nominal there.
TEST(Plot, LandingDrawsTheTerminalNominalFlown) {
  TempDir tmp;
  const fs::path run = WriteRun(tmp.path() / "landing", "landing.toml");
  const plot::RunLog log = plot::RunLog::Read(run / "log.csv");
  const auto figures =
      plot::RunFigures(log, plot::ReadRunInfo(run / "summary.json"), Model().schedule);
  const double end_m = Model().schedule.last_x_m();
  const auto& xn = log.Column("xn_m");
  const auto& hn = log.Column("hn_m");
  ASSERT_GT(*std::max_element(xn.begin(), xn.end()), end_m + 500) << "not a landing";
  for (const char* stem : {"altitude", "vx", "vz"}) {
    const plot::Panel& p = FigureNamed(figures, stem).panels.front();
    const plot::Series* terminal = nullptr;
    for (const plot::Series& s : p.series) {
      if (s.title.find("nominal (Table 3)") != std::string::npos) {
        EXPECT_LE(*std::max_element(s.x.begin(), s.x.end()), end_m + 1e-9) << stem;
      }
      if (s.title.find("terminal nominal") != std::string::npos) terminal = &s;
    }
    if (std::string(stem) != "altitude") {
      EXPECT_EQ(terminal, nullptr) << stem;
      continue;
    }
    ASSERT_NE(terminal, nullptr);
    // Every point is a row of the log past the schedule's end.
    std::size_t row = 0;
    for (std::size_t i = 0; i < terminal->x.size(); ++i) {
      while (row < xn.size() && !(xn[row] == terminal->x[i] && hn[row] == terminal->y[i])) ++row;
      ASSERT_LT(row, xn.size()) << "point " << i << " is not the log's";
      EXPECT_GT(xn[row], end_m);
    }
    EXPECT_LT(*std::min_element(terminal->y.begin(), terminal->y.end()), 1.0)
        << "down to the runway";
  }
}

TEST(Plot, Table4BarChartAndContactSheet) {
  TempDir tmp;
  const fs::path run = WriteRun(tmp.path() / "runs/run11-high50", "run11-high50.toml");
  // Three runs: one beside the report, one far off scale (as run 24), one that failed.
  WriteFile(tmp.path() / "t4.json", R"({"trim_velocity": "inertial", "runs": [
    {"run": 11, "scene": "run11-high50", "status": "reached-stop",
     "report": {"dh_m": 0.40, "dvx_mps": -0.05, "dvz_mps": 0.26},
     "ours": {"dh_m": 0.404, "dvx_mps": -0.047, "dvz_mps": 0.266}},
    {"run": 24, "scene": "run24-updraft5", "status": "reached-stop",
     "report": {"dh_m": 187.93, "dvx_mps": -7.72, "dvz_mps": -2.58},
     "ours": {"dh_m": 188.02, "dvx_mps": -7.72, "dvz_mps": -2.59}},
    {"run": 25, "scene": "run25-heavy10", "status": "non-finite",
     "report": {"dh_m": 0.0, "dvx_mps": 0.0, "dvz_mps": 0.0}, "ours": null}]})");
  std::map<std::string, plot::RunLog> logs;
  logs.emplace("run11-high50", plot::RunLog::Read(run / "log.csv"));
  const fs::path out = tmp.path() / "plots";
  const auto files = plot::WriteTable4Plots(out, tmp.path() / "t4.json", logs, Model().schedule);
  // The bars, three contact sheets, and run 11's Figure 10 a, b, c.
  EXPECT_EQ(files.size(), 14u);
  auto runs = plot::ReadTable4Json(tmp.path() / "t4.json");
  runs[0].log = logs.at("run11-high50");
  const auto figures = plot::Table4Figures(runs, Model().schedule);
  ASSERT_EQ(figures.size(), 7u);
  CheckFigures(figures, out, "TR-64");
  const Decoded bars = CheckPng(out / "table4_errors.png", 1200, 1100);
  const Rgb bar_fill{65, 119, 181};  // our blue at the bars' fill density of 0.85
  EXPECT_GT(CountNear(bars, bar_fill, 12), 2000);
  // The off-scale run's values are written on its bars.
  const std::string svg = ReadFile(out / "table4_errors.svg");
  EXPECT_NE(svg.find("+188.02"), std::string::npos);
  EXPECT_NE(svg.find("off scale"), std::string::npos);
  ExpectNoHiddenFiles(out);
}

TEST(Plot, Table4WithoutLogsDrawsOnlyTheBars) {
  TempDir tmp;
  WriteFile(tmp.path() / "t4.json",
            R"({"runs": [{"run": 10, "scene": "run10-nominal", "status": "reached-stop",
                "report": {"dh_m": 0, "dvx_mps": 0, "dvz_mps": 0},
                "ours": {"dh_m": 0.001, "dvx_mps": 0, "dvz_mps": -0.001}}]})");
  const auto files =
      plot::WriteTable4Plots(tmp.path(), tmp.path() / "t4.json", {}, Model().schedule);
  EXPECT_EQ(files.size(), 2u);
  EXPECT_TRUE(fs::exists(tmp.path() / "table4_errors.png"));
}

TEST(Plot, NominalFiguresWithASecondCurve) {
  TempDir tmp;
  // A denser schedule standing in for the synthesized one (eq. 14), to check it is drawn.
  std::vector<guidance::GuidancePoint> dense;
  for (double x = -3500; x <= -600; x += 50) dense.push_back(Model().schedule.At(x));
  for (std::size_t i = 0; i < dense.size(); ++i)
    dense[i].x_m = -3500 + 50.0 * static_cast<double>(i);
  const auto synthesized = guidance::GuidanceSchedule::FromPoints(dense, "test");
  const plot::ScheduleCurve curve{&synthesized, "synthesized (eqs. 14, 18-19)",
                                  "nominal at the synthesized points"};
  const plot::NominalPath path{
      "whole nominal", {-3500, -600, 0, 0}, {250, 30, 10, 0}, {25, 25, 0, 0}};
  const auto files = plot::WriteNominalPlots(tmp.path(), Model().schedule, curve, path);
  EXPECT_EQ(files.size(), 8u);
  const auto figures = plot::NominalFigures(Model().schedule, curve, path);
  CheckFigures(figures, tmp.path(), "stored (Table 3)");
  for (const char* stem : {"fig5_nominal_trajectory", "fig7_gain_cvx", "fig8_gain_cvz"}) {
    const Decoded d = CheckPng(tmp.path() / (std::string(stem) + ".png"), 960, 640);
    EXPECT_GT(CountNear(d, kOursBlue), 200) << stem << ": the second curve is missing";
    EXPECT_NE(ReadFile(tmp.path() / (std::string(stem) + ".svg")).find("synthesized"),
              std::string::npos);
  }
  // Eq. 14 is the gains' (the Riccati equation): Figures 5-6 draw a path, labelled as one.
  for (const char* stem : {"fig5_nominal_trajectory", "fig6_speed_altitude"}) {
    const std::string svg = ReadFile(tmp.path() / (std::string(stem) + ".svg"));
    EXPECT_NE(svg.find("nominal at the synthesized points"), std::string::npos) << stem;
    EXPECT_EQ(svg.find("eqs. 14"), std::string::npos) << stem;
  }
  EXPECT_NE(ReadFile(tmp.path() / "fig7_gain_cvx.svg").find("eqs. 14, 18-19"), std::string::npos);
}

TEST(Plot, TrimFiguresInTheReportsUnits) {
  TempDir tmp;
  const auto figures = plot::TrimFigures(Model().trim);
  ASSERT_EQ(figures.size(), 4u);
  // Values converted back from SI equal Table B-II as printed: theta_o(0 kts) = 9.30627 deg,
  // f(140 kts) = 1230.747 lb/hr, and B-IV's Mq/Iyy(80 kts) = -1.4243.
  const plot::Panel& theta = figures[0].panels[0];
  bool found_theta = false, found_fuel = false, found_mq = false;
  for (const plot::Series& s : theta.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.x[i] < 1e-9 && std::abs(s.y[i] - 9.30627) < 1e-9) found_theta = true;
    }
  }
  for (const plot::Series& s : figures[0].panels[3].series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::abs(s.x[i] - 140) < 1e-6 && std::abs(s.y[i] - 1230.747) < 1e-6) found_fuel = true;
    }
  }
  for (const plot::Series& s : figures[3].panels[2].series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::abs(s.x[i] - 80) < 1e-6 && std::abs(s.y[i] + 1.4243) < 1e-9) found_mq = true;
    }
  }
  EXPECT_TRUE(found_theta);
  EXPECT_TRUE(found_fuel);
  EXPECT_TRUE(found_mq);
  plot::WriteTrimPlots(tmp.path(), Model().trim);
  CheckFigures(figures, tmp.path(), "extrapolated");
}

TEST(Plot, CompareFiguresEveryModelAndTheDifferences) {
  TempDir tmp;
  // compare.csv as `vtolsim compare` writes it: two models here, the second 1 m higher.
  std::string csv =
      "x_m,h_rigid_m,vx_rigid_mps,vz_rigid_mps,h_point_mass_m,vx_point_mass_mps,"
      "vz_point_mass_mps,dh_point_mass_m,dvx_point_mass_mps,dvz_point_mass_mps\n";
  for (int i = 0; i <= 290; ++i) {
    const double x = -3500 + 10.0 * i, h = 250 - 0.07 * (x + 3500);
    csv += std::to_string(x) + "," + std::to_string(h) + ",25,2.5," + std::to_string(h + 1) +
           ",25.1,2.4,1,0.1,-0.1\n";
  }
  WriteFile(tmp.path() / "compare.csv", csv);
  WriteFile(tmp.path() / "compare.json", R"({"scene": "run11-high50", "models": []})");
  EXPECT_EQ(plot::WriteComparePlots(tmp.path(), tmp.path(), Model().schedule).size(), 2u);
  const auto figures = plot::CompareFigures(plot::RunLog::ReadSeries(tmp.path() / "compare.csv"),
                                            "run11-high50", Model().schedule);
  CheckFigures(figures, tmp.path(), "point-mass");
  EXPECT_GT(CountNear(CheckPng(tmp.path() / "compare.png", 1400, 1200), kOursBlue), 300);
  // The overlay's legend: the nominal, then one entry per model.
  ASSERT_EQ(figures[0].legend.size(), 3u);
  EXPECT_EQ(figures[0].legend[1].title, "rigid");
  EXPECT_EQ(figures[0].legend[2].title, "point-mass");
  // A landing's compare_time.csv: x too, against the time from the hover.
  std::string timed =
      "t_s,x_rigid_m,h_rigid_m,vx_rigid_mps,vz_rigid_mps,x_point_mass_m,h_point_mass_m,"
      "vx_point_mass_mps,vz_point_mass_mps,dx_point_mass_m,dh_point_mass_m,dvx_point_mass_mps,"
      "dvz_point_mass_mps\n";
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.1 * i, h = t < 5 ? 10 : 10 - 0.3 * (t - 5);
    timed += std::to_string(t) + ",0.1,10,0,0.3,0," + std::to_string(h) + ",0,0.3,-0.1,0,0,0\n";
  }
  WriteFile(tmp.path() / "compare_time.csv", timed);
  EXPECT_EQ(plot::WriteComparePlots(tmp.path(), tmp.path(), Model().schedule).size(), 4u);
  CheckFigures(plot::CompareTimeFigures(plot::RunLog::ReadSeries(tmp.path() / "compare_time.csv"),
                                        "landing"),
               tmp.path(), "point-mass");
  EXPECT_GT(CountNear(CheckPng(tmp.path() / "compare_time.png", 1400, 1600), kOursBlue), 300);
  WriteFile(tmp.path() / "other.csv", "x_m,other\n1,2\n");
  EXPECT_THROW(plot::CompareFigures(plot::RunLog::ReadSeries(tmp.path() / "other.csv"), "x",
                                    Model().schedule),
               InputError);  // no model columns
}

TEST(Plot, MissingGnuplotIsAnInputErrorAndWritesNothing) {
  TempDir tmp;
  const plot::PlotOptions missing{"/nonexistent/gnuplot"};
  try {
    plot::WriteTrimPlots(tmp.path() / "out", Model().trim, missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plot::CheckGnuplot(missing), InputError);
  EXPECT_TRUE(fs::is_empty(tmp.path() / "out"));
  EXPECT_NO_THROW(plot::CheckGnuplot({}));
}

TEST(Plot, FailingGnuplotLeavesNoFiles) {
  TempDir tmp;
  // `false` runs and fails, as gnuplot would on a broken script.
  EXPECT_THROW(plot::WriteTrimPlots(tmp.path(), Model().trim, {"false"}), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(PlotScript, DataInlineOnceAndBothTerminals) {
  plot::Figure f = plot::Page("f", "", 300, 200);
  plot::Panel p;
  p.series.push_back({"a_b", {0, 1, 2}, {1, std::nan(""), 3}, plot::OursStyle()});
  p.series.push_back({"dashed: extrapolated", {}, {}, plot::NominalStyle(), true});
  f.panels.push_back(p);
  const std::string s = plot::GnuplotScript({{&f, "out.png", "out.svg"}});
  EXPECT_NE(s.find("$f0p0s0 << EOD\n0 1\n1 NaN\n2 3\nEOD"), std::string::npos) << s;
  EXPECT_EQ(s.find("$f0p0s1"), std::string::npos) << "a key-only entry has no data";
  EXPECT_NE(s.find("keyentry"), std::string::npos);
  EXPECT_NE(s.find("set terminal pngcairo size 300,200"), std::string::npos);
  EXPECT_NE(s.find("set terminal svg size 300,200"), std::string::npos);
  EXPECT_NE(s.find("set output \"out.png\""), std::string::npos);
  EXPECT_EQ(plot::EscapeEnhanced("run_1^{x}"), "run\\_1\\^\\{x\\}");
}

TEST(PlotScript, ABandIsFilledBetweenItsTwoEdges) {
  plot::Figure f = plot::Page("f", "", 300, 200);
  plot::Panel p;
  p.series.push_back(plot::BandSeries("p5 to p95", {0, 1}, {-1, -2}, {1, 2}, "#8fb6df"));
  p.series.push_back(plot::VerticalLine("mean", 0.5, 0, 1.5, plot::NominalStyle()));
  f.panels.push_back(p);
  const std::string s = plot::GnuplotScript({{&f, "out.png", "out.svg"}});
  EXPECT_NE(s.find("$f0p0s0 << EOD\n0 -1 1\n1 -2 2\nEOD"), std::string::npos) << s;
  EXPECT_NE(s.find("$f0p0s1 << EOD\n0.5 0\n0.5 1.5\nEOD"), std::string::npos) << s;
  EXPECT_NE(s.find("using 1:2:3 with filledcurves fc rgb \"#8fb6df\""), std::string::npos) << s;
  EXPECT_EQ(plot::FitRange(p.series, 0, 0).max, 2);  // a band's upper edge counts
  p.series[0].y_upper.pop_back();
  f.panels[0] = p;
  EXPECT_THROW(plot::GnuplotScript({{&f, "out.png", "out.svg"}}), std::logic_error);
}

TEST(PlotScript, TooManyPanelsForTheLayoutIsABug) {
  plot::Figure f = plot::Page("f", "", 300, 200, 1, 1);
  f.panels.resize(2);
  EXPECT_THROW(plot::GnuplotScript({{&f, "a.png", "a.svg"}}), std::logic_error);
}

TEST(PlotLog, ReadsColumnsByNameAndRejectsBadRows) {
  TempDir tmp;
  WriteFile(tmp.path() / "ok.csv", "t_s,x_m,new_col\n0,-3500,1\n0.5,-3490,2\n");
  const plot::RunLog log = plot::RunLog::Read(tmp.path() / "ok.csv");
  EXPECT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.Column("x_m")[1], -3490);
  EXPECT_EQ(log.Column("new_col")[1], 2);  // a column added to the log later
  EXPECT_THROW(log.Column("h_m"), InputError);
  // The log reader's rules, the renderer's too (base/log_reader.h): no nan, no inf.
  WriteFile(tmp.path() / "nan.csv", "t_s,x_m\n0,-3500\n0.5,nan\n");
  EXPECT_NE(InputErrorOf([&] {
              plot::RunLog::Read(tmp.path() / "nan.csv");
            }).find("nan.csv:3: column 'x_m': 'nan' is not a finite number"),
            std::string::npos);
  WriteFile(tmp.path() / "ragged.csv", "t_s,x_m\n0,1\n2\n");
  try {
    plot::RunLog::Read(tmp.path() / "ragged.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv:3"), std::string::npos) << e.what();
  }
  WriteFile(tmp.path() / "text.csv", "t_s,x_m\n0,abc\n");
  EXPECT_THROW(plot::RunLog::Read(tmp.path() / "text.csv"), InputError);
  // The log's one text column, the phase, is skipped; the columns after it still read.
  WriteFile(tmp.path() / "phase.csv", "t_s,phase,x_m\n0,level,-3500\n0.5,glide,-3490\n");
  const plot::RunLog with_phase = plot::RunLog::Read(tmp.path() / "phase.csv");
  EXPECT_EQ(with_phase.Column("x_m")[1], -3490);
  EXPECT_THROW(with_phase.Column("phase"), InputError);
  EXPECT_THROW(plot::RunLog::Read(tmp.path() / "missing.csv"), InputError);
}

TEST(PlotLog, ThinningKeepsBothEnds) {
  const auto rows = plot::ThinnedRows(11614, 1500);
  EXPECT_LE(rows.size(), 1501u);
  EXPECT_EQ(rows.front(), 0u);
  EXPECT_EQ(rows.back(), 11613u);
  EXPECT_EQ(plot::ThinnedRows(3, 1500).size(), 3u);
  EXPECT_TRUE(plot::ThinnedRows(0, 10).empty());
}

TEST(PlotLog, InMemoryLogHasThePlottedColumns) {
  const sim::RunResult r = sim::RunScene(Model(), LoadSceneNamed("run10-nominal.toml"));
  const plot::RunLog log = plot::RunLog::FromRows(r.log);
  EXPECT_EQ(log.rows(), r.log.size());
  for (const char* c : {"x_m", "h_m", "hn_m", "vx_mps", "vz_mps"}) EXPECT_NO_THROW(log.Column(c));
}

}  // namespace
}  // namespace vtol::test
