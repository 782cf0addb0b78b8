#include "plot/overlay_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/log_schema.h"
#include "io/schedule_csv.h"
#include "plot/gnuplot_script.h"
#include "plot/run_plots.h"
#include "plot/schedule_series.h"
#include "plot/time_history_plots.h"
#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

namespace column = base::log_column;

constexpr std::size_t kMaxPoints = 1500;  // per curve

struct Quantity {
  std::string_view column;  // of log.csv
  const char* name;
  const char* axis_label;
  std::optional<Nominal> nominal;  // against range only
  double min_span;
  std::optional<Range> RunLimits::*limits = nullptr;  // drawn as bands when the runs share them
};

// The runs' common limits of a kind; none when one run has none or they differ.
std::optional<Range> SharedLimits(const std::vector<OverlayRun>& runs,
                                  std::optional<Range> RunLimits::*kind) {
  const std::optional<Range>& first = runs.front().limits.*kind;
  for (const OverlayRun& run : runs) {
    const std::optional<Range>& l = run.limits.*kind;
    if (!l || !first || l->min != first->min || l->max != first->max) return std::nullopt;
  }
  return first;
}

// The log's column against x (range or time), thinned.
Series CurveOf(const RunLog& log, std::string_view x_column, std::string_view y_column) {
  const std::vector<double>& x = log.Column(x_column);
  const std::vector<double>& y = log.Column(y_column);
  Series s;
  for (const std::size_t i : ThinnedRows(log.rows(), kMaxPoints)) {
    s.x.push_back(x[i]);
    s.y.push_back(y[i]);
  }
  return s;
}

Range SpanOf(const std::vector<OverlayRun>& runs, std::string_view x_column) {
  Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const OverlayRun& run : runs) {
    const std::vector<double>& x = run.log.Column(x_column);
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    r.min = std::min(r.min, *lo);
    r.max = std::max(r.max, *hi);
  }
  return r;
}

Figure OverlayFigure(const std::vector<OverlayRun>& runs, const std::string& stem,
                     const std::string& title, std::string_view x_column, const char* x_label,
                     const std::vector<Quantity>& quantities, int cols,
                     const guidance::GuidanceSchedule* nominal, const std::string& nominal_label) {
  const int rows = static_cast<int>((quantities.size() + static_cast<std::size_t>(cols) - 1) /
                                    static_cast<std::size_t>(cols));
  Figure fig = Page(stem, title, cols == 1 ? 1000 : 1400, 60 + 400 * rows, rows, cols);
  Axis x;
  x.label = x_label;
  x.range = SpanOf(runs, x_column);
  std::vector<std::string> names;
  for (const OverlayRun& run : runs) names.push_back(run.name);
  std::optional<Series> legend_reference;
  bool banded = false;
  for (const Quantity& q : quantities) {
    std::vector<Series> curves;
    for (const OverlayRun& run : runs) curves.push_back(CurveOf(run.log, x_column, q.column));
    std::optional<Series> reference;
    if (nominal && q.nominal && x.range->min < nominal->last_x_m()) {
      // The schedule ends at start-flare: no flat line past it in a touchdown run.
      reference = NominalSeries(*nominal, *q.nominal, x.range->min,
                                std::min(x.range->max, nominal->last_x_m()), nominal_label);
      legend_reference = reference;
    }
    Panel p = OverlayPanel(q.name, x, q.axis_label, std::move(curves), q.min_span, reference);
    if (q.limits) {
      if (const std::optional<Range> shared = SharedLimits(runs, q.limits)) {
        FitWithLimitBands(p, shared, true, q.min_span);
        banded = true;
      }
    }
    fig.panels.push_back(std::move(p));
  }
  fig.legend = OverlayLegend(names, legend_reference);
  if (banded) {
    Style band;
    band.band = true;
    band.color = kLimitBandColor;
    fig.legend.push_back({"beyond the control travel", {}, {}, band, true});
  }
  return fig;
}

// The directory's name in the legend when two runs have the same scene.
std::vector<std::string> LegendNames(const std::vector<std::filesystem::path>& dirs,
                                     const std::vector<std::string>& scenes) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const bool shared = std::count(scenes.begin(), scenes.end(), scenes[i]) > 1;
    names.push_back(EscapeEnhanced(
        shared ? fmt::format("{} ({})", scenes[i], dirs[i].filename().string()) : scenes[i]));
  }
  return names;
}

}  // namespace

Style OverlayStyle(std::size_t index) {
  return index == 0 ? OursStyle() : CategoryStyle(index);
}

Panel OverlayPanel(std::string title, Axis x, std::string y_label, std::vector<Series> curves,
                   double min_span, const std::optional<Series>& reference,
                   std::size_t first_style) {
  Panel p;
  p.title = std::move(title);
  p.x = std::move(x);
  p.y.label = std::move(y_label);
  p.key = "off";
  if (reference) p.series.push_back(*reference);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    curves[i].style = OverlayStyle(first_style + i);
    p.series.push_back(std::move(curves[i]));
  }
  p.y.range = FitRange(p.series, 0.06, min_span);
  return p;
}

std::vector<Series> OverlayLegend(const std::vector<std::string>& names,
                                  const std::optional<Series>& reference) {
  std::vector<Series> legend;
  if (reference) legend.push_back({reference->title, {}, {}, reference->style, true});
  for (std::size_t i = 0; i < names.size(); ++i) {
    legend.push_back({names[i], {}, {}, OverlayStyle(i), true});
  }
  return legend;
}

std::vector<Figure> OverlayFigures(const std::vector<OverlayRun>& runs,
                                   const guidance::GuidanceSchedule* nominal,
                                   const std::string& nominal_label) {
  if (runs.empty()) throw InputError("an overlay needs at least one run");
  for (const OverlayRun& run : runs) {
    if (run.log.rows() == 0) throw InputError("run " + run.name + ": the log has no rows");
  }
  const std::string what = fmt::format("{} run{}", runs.size(), runs.size() == 1 ? "" : "s");
  const Figure range = OverlayFigure(
      runs, "overlay", what + " against range", column::x_m,
      "Range x [m]  (negative before touchdown)",
      {{column::h_m, "Altitude", "Altitude h [m]", Nominal::kAltitude, 10.0},
       {column::vx_mps, "Downrange velocity", "V_x [m/s]", Nominal::kVx, 1.0},
       {column::vz_mps, "Vertical velocity", "V_z [m/s]  (+ descending)", Nominal::kVz, 1.0}},
      1, nominal, nominal_label);
  const Figure time = OverlayFigure(
      runs, "overlay_history", what + " against time", column::t_s, "Time t [s]",
      {{column::h_m, "Altitude", "h [m]", std::nullopt, 10.0},
       {column::theta_deg, "Pitch attitude", "θ [deg]", std::nullopt, 2.0},
       {column::vx_mps, "Downrange velocity", "V_x [m/s]", std::nullopt, 1.0},
       {column::q_dps, "Pitch rate", "q [deg/s]", std::nullopt, 1.0},
       {column::vz_mps, "Vertical velocity", "V_z [m/s]  (+ descending)", std::nullopt, 1.0},
       {column::de_cm, "Longitudinal stick", "δ_e [cm]", std::nullopt, 1.0,
        &RunLimits::longitudinal_cm},
       {column::dc_cm, "Collective stick", "δ_c [cm]", std::nullopt, 1.0,
        &RunLimits::collective_cm}},
      2, nullptr, "");
  return {range, time};
}

std::vector<std::filesystem::path> WriteOverlayPlots(
    const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out_dir,
    const PlotOptions& options) {
  std::vector<std::string> scenes;
  std::vector<RunLog> logs;
  std::vector<RunLimits> limits;
  std::vector<std::string> schedules;  // schedule.csv's text; empty: none
  std::string nominal_label = "nominal";
  for (const std::filesystem::path& dir : run_dirs) {
    if (!std::filesystem::exists(dir / "log.csv")) {
      throw InputError(dir, 0,
                       "not a run directory (no log.csv): only runs are overlaid with --out");
    }
    logs.push_back(RunLog::Read(dir / "log.csv"));
    limits.push_back(std::filesystem::exists(dir / "scene.toml") ? ReadRunLimits(dir / "scene.toml")
                                                                 : RunLimits{});
    if (std::filesystem::exists(dir / "summary.json")) {
      const RunInfo info = ReadRunInfo(dir / "summary.json");
      scenes.push_back(info.scene);
      if (schedules.empty()) nominal_label = info.nominal_label;
    } else {
      scenes.push_back(dir.filename().string());
    }
    const std::filesystem::path flown = dir / "schedule.csv";
    schedules.push_back(std::filesystem::exists(flown) ? base::ReadWholeFile(flown, "schedule")
                                                       : std::string());
  }
  const std::vector<std::string> names = LegendNames(run_dirs, scenes);
  std::vector<OverlayRun> runs;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    runs.push_back({names[i], std::move(logs[i]), limits[i]});
  }
  // One nominal only when every run flew the same one: another would be a guess.
  std::optional<guidance::GuidanceSchedule> nominal;
  if (!schedules.front().empty() &&
      std::all_of(schedules.begin(), schedules.end(),
                  [&](const std::string& s) { return s == schedules.front(); })) {
    nominal = io::ReadScheduleCsv(run_dirs.front() / "schedule.csv");
  }
  return WriteFigures(out_dir, OverlayFigures(runs, nominal ? &*nominal : nullptr, nominal_label),
                      options);
}

}  // namespace vtol::plot
