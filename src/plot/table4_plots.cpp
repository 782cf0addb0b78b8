#include "plot/table4_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/log_schema.h"
#include "plot/gnuplot_script.h"
#include "plot/report_figures.h"
#include "plot/run_plots.h"
#include "plot/schedule_series.h"
#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

constexpr std::size_t kSheetColumns = 5;
constexpr std::size_t kSheetPoints = 400;  // per curve: panels are ~350 px wide
// A run whose error is this many times the next largest run's is drawn clipped (run 24's
// 188 m beside everyone else's 0.4 m), so the other bars stay readable.
constexpr double kOffScaleRatio = 4.0;

struct ErrorKind {
  const char* title;
  const char* axis_label;
  const char* unit;
  double sim::TerminalErrors::*member;
};

const std::vector<ErrorKind>& ErrorKinds() {
  static const std::vector<ErrorKind> kinds = {
      {"Altitude error at start-flare", "δh_f [m]", "m", &sim::TerminalErrors::dh_m},
      {"Downrange velocity error at start-flare", "δV_{x_f} [m/s]", "m/s",
       &sim::TerminalErrors::dvx_mps},
      {"Vertical velocity error at start-flare", "δV_{z_f} [m/s]", "m/s",
       &sim::TerminalErrors::dvz_mps}};
  return kinds;
}

double Magnitude(const Table4Run& r, const ErrorKind& k) {
  double m = 0;
  if (r.ours) m = std::max(m, std::abs((*r.ours).*k.member));
  if (r.report) m = std::max(m, std::abs((*r.report).*k.member));
  return m;
}

// The y half-range, and which runs lie beyond it.
std::pair<double, std::vector<bool>> BarScale(const std::vector<Table4Run>& runs,
                                              const ErrorKind& k) {
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return Magnitude(runs[a], k) > Magnitude(runs[b], k);
  });
  std::vector<bool> off_scale(runs.size(), false);
  std::size_t top = 0;
  while (top + 1 < order.size() &&
         Magnitude(runs[order[top]], k) > kOffScaleRatio * Magnitude(runs[order[top + 1]], k) &&
         Magnitude(runs[order[top + 1]], k) > 0) {
    off_scale[order[top++]] = true;
  }
  const double largest = order.empty() ? 0 : Magnitude(runs[order[top]], k);
  return {std::max(1.3 * largest, 0.05), off_scale};
}

std::optional<sim::TerminalErrors> ErrorsFrom(const nlohmann::json& j) {
  if (!j.is_object()) return std::nullopt;
  return sim::TerminalErrors{j.at("dh_m").get<double>(), j.at("dvx_mps").get<double>(),
                             j.at("dvz_mps").get<double>()};
}

Label BarValue(double x, double value, double limit, const char* color) {
  Label l = DataLabel(x, (value > 0 ? 0.5 : -0.5) * limit, SignedFixed(value, 2), "center", 0.85);
  l.rotate_deg = 90;
  l.color = color;
  return l;
}

Panel ErrorPanel(const std::vector<Table4Run>& runs, const ErrorKind& k) {
  const auto [limit, off_scale] = BarScale(runs, k);
  Panel p;
  p.title = k.title;
  p.y.label = k.axis_label;
  p.y.range = Range{-limit, limit};
  p.x.label = "TR-64 run (Table 4)";
  p.x.range = Range{-0.6, static_cast<double>(runs.size()) - 0.4};
  p.zero_line = true;
  p.key = "off";
  Style ours = OursStyle(), report = ReportStyle();
  ours.bars = report.bars = true;
  ours.bar_width = report.bar_width = 0.38;
  Series s_ours{"vtolsim", {}, {}, ours}, s_report{"TR-64 Table 4", {}, {}, report};
  std::string clipped;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Table4Run& r = runs[i];
    const double x = static_cast<double>(i);
    p.x.tics.emplace_back(x, std::to_string(r.run));
    if (r.ours) {
      s_ours.x.push_back(x - 0.2);
      s_ours.y.push_back((*r.ours).*k.member);
    } else {
      p.labels.push_back(DataLabel(x - 0.2, 0.05 * limit, "×", "center", 1.2));
    }
    if (r.report) {
      s_report.x.push_back(x + 0.2);
      s_report.y.push_back((*r.report).*k.member);
    }
    if (off_scale[i]) {
      // The clipped bars carry their values, written up the bar.
      if (r.ours) p.labels.push_back(BarValue(x - 0.2, (*r.ours).*k.member, limit, "#ffffff"));
      if (r.report) p.labels.push_back(BarValue(x + 0.2, (*r.report).*k.member, limit, "#000000"));
      clipped += (clipped.empty() ? "" : ", ") + std::to_string(r.run);
    }
  }
  p.series = {s_ours, s_report};
  if (!clipped.empty()) {
    p.title += fmt::format("  (run {} off scale: its values are written on its bars)", clipped);
  }
  return p;
}

std::string ShortName(const Table4Run& r) {
  // "run11-high50" -> "high50": the run number is already in the title.
  const std::string prefix = fmt::format("run{}-", r.run);
  return r.scene.rfind(prefix, 0) == 0 ? r.scene.substr(prefix.size()) : r.scene;
}

// One quantity of a contact sheet.
struct SheetQuantity {
  const char* stem;
  const char* name;  // in the title
  std::string_view column;
  Nominal nominal;
  const char* axis_label;
  const char* error_name;
  const char* unit;
  double sim::TerminalErrors::*error;
  double min_span;
  bool from_zero;  // altitude: the axis from the runway up
};

const std::vector<SheetQuantity>& SheetQuantities() {
  static const std::vector<SheetQuantity> q = {
      {"table4_altitude", "Altitude", base::log_column::h_m, Nominal::kAltitude, "Altitude h [m]",
       "δh_f", "m", &sim::TerminalErrors::dh_m, 10.0, true},
      {"table4_vx", "Downrange velocity", base::log_column::vx_mps, Nominal::kVx, "V_x [m/s]",
       "δV_{x_f}", "m/s", &sim::TerminalErrors::dvx_mps, 1.0, false},
      {"table4_vz", "Vertical velocity", base::log_column::vz_mps, Nominal::kVz,
       "V_z [m/s]  (+ descending)", "δV_{z_f}", "m/s", &sim::TerminalErrors::dvz_mps, 1.0, false}};
  return q;
}

Figure ContactSheet(const std::vector<Table4Run>& runs, const guidance::GuidanceSchedule& schedule,
                    const SheetQuantity& q) {
  std::vector<const Table4Run*> drawn;
  for (const Table4Run& r : runs) {
    if (r.log && r.log->rows() > 0) drawn.push_back(&r);
  }
  const std::size_t rows = (drawn.size() + kSheetColumns - 1) / kSheetColumns;
  Figure fig = Page(q.stem,
                    fmt::format("{} vs range, every run of TR-64 Table 4: vtolsim solid, stored "
                                "nominal (Table 3) dashed",
                                q.name),
                    1800, static_cast<int>(80 + 330 * rows), static_cast<int>(rows),
                    static_cast<int>(kSheetColumns));
  fig.font_scale = 0.8;
  fig.fixed_margins = true;
  // One range for every panel, so the runs compare at a glance.
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (const Table4Run* r : drawn) {
    const auto& x = r->log->Column(base::log_column::x_m);
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    x_lo = std::min(x_lo, *lo);
    x_hi = std::max(x_hi, *hi);
  }
  std::vector<Series> all;
  for (std::size_t n = 0; n < drawn.size(); ++n) {
    const Table4Run& r = *drawn[n];
    Panel p;
    p.title = fmt::format("Run {}: {}", r.run, EscapeEnhanced(ShortName(r)));
    p.x.label = n + kSheetColumns >= drawn.size() ? "Range x [m]" : "";
    p.y.label = n % kSheetColumns == 0 ? q.axis_label : "";
    p.x.range = Range{x_lo, x_hi};
    p.key = "off";
    p.series.push_back(
        NominalSeries(schedule, q.nominal, x_lo, std::min(x_hi, schedule.last_x_m()), "nominal"));
    Series ours{"vtolsim", {}, {}, OursStyle()};
    const auto& x = r.log->Column(base::log_column::x_m);
    const auto& y = r.log->Column(q.column);
    for (const std::size_t i : ThinnedRows(r.log->rows(), kSheetPoints)) {
      ours.x.push_back(x[i]);
      ours.y.push_back(y[i]);
    }
    p.series.push_back(std::move(ours));
    std::string note =
        r.ours ? fmt::format("{} = {} {}", q.error_name, SignedFixed((*r.ours).*q.error, 2), q.unit)
               : "did not reach start-flare: " + EscapeEnhanced(r.status);
    if (r.report) note += "  (TR-64 " + SignedFixed((*r.report).*q.error, 2) + ")";
    p.labels.push_back(GraphLabel(0.04, 0.08, note));
    all.insert(all.end(), p.series.begin(), p.series.end());
    fig.panels.push_back(std::move(p));
  }
  const Range y = FitRange(all, 0.05, q.min_span);
  for (Panel& p : fig.panels) p.y.range = Range{q.from_zero ? std::min(0.0, y.min) : y.min, y.max};
  return fig;
}

// What a run's figures say of it: Table 4's errors, ours and the report's.
RunInfo InfoOf(const Table4Run& r) {
  RunInfo info;
  info.scene = r.scene;
  info.report_run = r.run;
  info.status = r.status;
  info.ours = r.ours;
  info.report = r.report;
  return info;
}

// Figures 9a..23c of the runs with a log, numbered and captioned as the report's.
std::vector<Figure> ReportRunFigures(const std::vector<Table4Run>& runs,
                                     const guidance::GuidanceSchedule& schedule) {
  std::vector<Figure> figures;
  for (const Table4Run& r : runs) {
    const std::optional<ReportFigure> f = ReportFigureOf(r.run);
    if (!f || !r.log || r.log->rows() == 0) continue;
    for (int panel = 0; panel < 3; ++panel) {
      figures.push_back(
          RunQuantityFigure(*r.log, InfoOf(r), schedule, f->panels[static_cast<std::size_t>(panel)],
                            ReportFigureStem(*f, panel), ReportFigureCaption(*f, panel)));
    }
  }
  return figures;
}

}  // namespace

std::vector<Table4Run> ReadTable4Json(const std::filesystem::path& path) {
  const std::string text = base::ReadWholeFile(path, "Table 4 results");
  std::vector<Table4Run> runs;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    for (const nlohmann::json& r : j.at("runs")) {
      Table4Run run;
      run.run = r.at("run").get<int>();
      run.scene = r.at("scene").get<std::string>();
      run.status = r.value("status", "");
      if (r.contains("ours")) run.ours = ErrorsFrom(r["ours"]);
      if (r.contains("report")) run.report = ErrorsFrom(r["report"]);
      runs.push_back(std::move(run));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not a `vtolsim table4 --json` file: ") + e.what());
  }
  if (runs.empty()) throw InputError(path, 0, "no runs");
  return runs;
}

std::vector<Figure> Table4Figures(const std::vector<Table4Run>& runs,
                                  const guidance::GuidanceSchedule& schedule) {
  Figure bars = Page("table4_errors",
                     "Terminal errors at start-flare (x = -600 m): vtolsim (blue) beside TR-64 "
                     "Table 4 (grey)",
                     1200, 1100, 3, 1);
  bars.fixed_margins = true;
  for (const ErrorKind& k : ErrorKinds()) bars.panels.push_back(ErrorPanel(runs, k));
  for (std::size_t i = 0; i + 1 < bars.panels.size(); ++i) bars.panels[i].x.label.clear();
  bars.panels.back().key = "bmargin center horizontal";
  std::vector<Figure> figures = {bars};
  if (std::any_of(runs.begin(), runs.end(), [](const Table4Run& r) { return r.log.has_value(); })) {
    for (const SheetQuantity& q : SheetQuantities()) {
      figures.push_back(ContactSheet(runs, schedule, q));
    }
    const std::vector<Figure> numbered = ReportRunFigures(runs, schedule);
    figures.insert(figures.end(), numbered.begin(), numbered.end());
  }
  return figures;
}

std::vector<std::filesystem::path> WriteTable4Plots(
    const std::filesystem::path& out_dir, const std::filesystem::path& table4_json,
    const std::map<std::string, RunLog>& logs_by_scene, const guidance::GuidanceSchedule& schedule,
    const PlotOptions& options) {
  std::vector<Table4Run> runs = ReadTable4Json(table4_json);
  for (Table4Run& r : runs) {
    if (const auto it = logs_by_scene.find(r.scene); it != logs_by_scene.end()) r.log = it->second;
  }
  return WriteFigures(out_dir, Table4Figures(runs, schedule), options);
}

}  // namespace vtol::plot
