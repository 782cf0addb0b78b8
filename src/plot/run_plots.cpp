#include "plot/run_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/log_schema.h"
#include "io/schedule_csv.h"
#include "plot/gnuplot_script.h"
#include "plot/schedule_series.h"
#include "plot/time_history_plots.h"
#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

// Enough for a smooth curve at any size we draw; keeps each SVG near 100 kB.
constexpr std::size_t kMaxPoints = 1500;

constexpr const char* kRangeLabel = "Range x [m]  (negative before touchdown)";

struct Quantity {
  const char* stem;
  std::string_view column;  // of log.csv
  Nominal nominal;
  const char* name;        // panel title
  const char* axis_label;  // with units
  const char* error_name;  // the Table 4 column, enhanced text
  const char* unit;
  double sim::TerminalErrors::*error;
  double min_span;  // of the y axis, in its unit
};

const std::vector<Quantity>& Quantities() {
  static const std::vector<Quantity> q = {
      {"altitude", base::log_column::h_m, Nominal::kAltitude, "Altitude", "Altitude h [m]", "δh_f",
       "m", &sim::TerminalErrors::dh_m, 10.0},
      {"vx", base::log_column::vx_mps, Nominal::kVx, "Downrange velocity",
       "Downrange velocity V_x [m/s]", "δV_{x_f}", "m/s", &sim::TerminalErrors::dvx_mps, 1.0},
      {"vz", base::log_column::vz_mps, Nominal::kVz, "Vertical velocity",
       "Vertical velocity V_z [m/s]  (+ descending)", "δV_{z_f}", "m/s",
       &sim::TerminalErrors::dvz_mps, 1.0}};
  return q;
}

}  // namespace

std::string RunTitle(const RunInfo& info) {
  std::string title =
      info.report_run > 0 ? fmt::format("Run {}", info.report_run) : EscapeEnhanced(info.scene);
  if (!info.description.empty()) title += ": " + info.description;
  if (!info.status.empty() && info.status != "reached-stop") title += "  [" + info.status + "]";
  return title;
}

namespace {

// "δh_f = +0.40 m at x = -600 m (TR-64: +0.40 m)", or empty when the run did not finish.
std::string TerminalNote(const RunInfo& info, const Quantity& q) {
  if (!info.ours) return "";
  std::string note =
      fmt::format("{} = {} {}", q.error_name, SignedFixed((*info.ours).*q.error, 2), q.unit);
  if (info.terminal_x_m) note += fmt::format(" at x = {:.0f} m", *info.terminal_x_m);
  if (info.report)
    note += fmt::format("  (TR-64: {} {})", SignedFixed((*info.report).*q.error, 2), q.unit);
  return note;
}

Series OursSeries(const RunLog& log, const std::vector<std::size_t>& rows, std::string_view column,
                  const std::string& title) {
  const std::vector<double>& x = log.Column(base::log_column::x_m);
  const std::vector<double>& y = log.Column(column);
  Series s{title, {}, {}, OursStyle()};
  for (const std::size_t i : rows) {
    s.x.push_back(x[i]);
    s.y.push_back(y[i]);
  }
  return s;
}

// The nominal flown past the schedule's end (a landing's flare, hover and vertical descent,
// which the range-indexed schedule cannot hold): the log's own (xn_m, hn_m).
std::optional<Series> TerminalNominal(const RunLog& log, const std::vector<std::size_t>& rows,
                                      double schedule_end_m) {
  const auto& names = log.names();
  for (const std::string_view c : {base::log_column::xn_m, base::log_column::hn_m}) {
    if (std::find(names.begin(), names.end(), c) == names.end()) return std::nullopt;
  }
  const std::vector<double>& xn = log.Column(base::log_column::xn_m);
  const std::vector<double>& hn = log.Column(base::log_column::hn_m);
  Style style = NominalStyle();
  style.dash = 3;
  Series s{"terminal nominal flown (the log's xn\\_m, hn\\_m)", {}, {}, style};
  for (const std::size_t i : rows) {
    if (xn[i] <= schedule_end_m) continue;
    s.x.push_back(xn[i]);
    s.y.push_back(hn[i]);
  }
  if (s.x.empty()) return std::nullopt;
  return s;
}

Panel QuantityPanel(const RunLog& log, const std::vector<std::size_t>& rows, const RunInfo& info,
                    const guidance::GuidanceSchedule& schedule, const Quantity& q,
                    const std::string& title) {
  const std::vector<double>& x = log.Column(base::log_column::x_m);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const std::string ours =
      info.report_run > 0 ? fmt::format("run {} (vtolsim)", info.report_run) : "vtolsim";
  Panel p;
  p.title = title;
  p.x.label = kRangeLabel;
  p.y.label = q.axis_label;
  // The schedule ends at start-flare: no flat line past it in a landing.
  if (*lo < schedule.last_x_m()) {
    p.series.push_back(NominalSeries(schedule, q.nominal, *lo, std::min(*hi, schedule.last_x_m()),
                                     info.nominal_label));
  }
  if (q.nominal == Nominal::kAltitude && *hi > schedule.last_x_m()) {
    if (auto terminal = TerminalNominal(log, rows, schedule.last_x_m())) {
      p.series.push_back(std::move(*terminal));
    }
  }
  p.series.push_back(OursSeries(log, rows, q.column, ours));
  p.x.range = Range{*lo, *hi};
  p.y.range = FitRange(p.series, 0.06, q.min_span);
  // Altitude falls along the approach, so the top right stays clear for the legend.
  p.key = q.nominal == Nominal::kAltitude ? "top right" : "bmargin center horizontal";
  return p;
}

std::optional<sim::TerminalErrors> ErrorsFrom(const nlohmann::json& j) {
  if (!j.is_object()) return std::nullopt;
  return sim::TerminalErrors{j.value("dh_m", 0.0), j.value("dvx_mps", 0.0),
                             j.value("dvz_mps", 0.0)};
}

}  // namespace

RunInfo ReadRunInfo(const std::filesystem::path& summary_json) {
  const std::string text = base::ReadWholeFile(summary_json, "run summary");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json, 0, std::string("not valid JSON: ") + e.what());
  }
  RunInfo info;
  try {
    info.scene = j.value("scene", summary_json.parent_path().filename().string());
    info.description = j.value("description", "");
    info.report_run = j.value("report_run", 0);
    info.status = j.value("status", "");
    if (j.contains("terminal") && j["terminal"].is_object()) {
      info.ours = ErrorsFrom(j["terminal"]);
      if (j["terminal"].contains("x_m")) info.terminal_x_m = j["terminal"]["x_m"].get<double>();
    }
    if (j.contains("report")) info.report = ErrorsFrom(j["report"]);
    if (j.contains("provenance")) {
      info.nominal_label = j["provenance"]["schedule_flown"].value("label", info.nominal_label);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json, 0, std::string("unexpected summary: ") + e.what());
  }
  return info;
}

Figure RunQuantityFigure(const RunLog& log, const RunInfo& info,
                         const guidance::GuidanceSchedule& schedule, RunQuantity quantity,
                         std::string stem, const std::string& caption) {
  if (log.rows() == 0) throw InputError("run " + info.scene + ": the log has no rows");
  const Quantity& q = Quantities()[static_cast<std::size_t>(quantity)];
  const std::string note = TerminalNote(info, q);
  Figure fig = Page(std::move(stem), "", 960, 640);
  fig.panels.push_back(QuantityPanel(log, ThinnedRows(log.rows(), kMaxPoints), info, schedule, q,
                                     note.empty() ? caption : caption + "\n" + note));
  return fig;
}

std::vector<Figure> RunFigures(const RunLog& log, const RunInfo& info,
                               const guidance::GuidanceSchedule& schedule) {
  if (log.rows() == 0) throw InputError("run " + info.scene + ": the log has no rows");
  const std::vector<std::size_t> rows = ThinnedRows(log.rows(), kMaxPoints);
  const std::string title = RunTitle(info);
  std::vector<Figure> figures;
  Figure stacked = Page("approach", title, 960, 1280, 3, 1);
  stacked.fixed_margins = true;
  for (const Quantity& q : Quantities()) {
    const std::string note = TerminalNote(info, q);
    Figure single = Page(q.stem, "", 960, 640);
    single.panels.push_back(QuantityPanel(
        log, rows, info, schedule, q,
        fmt::format("{} vs range — {}{}", q.name, title, note.empty() ? "" : "\n" + note)));
    figures.push_back(std::move(single));
    Panel p = QuantityPanel(log, rows, info, schedule, q,
                            note.empty() ? q.name : std::string(q.name) + " — " + note);
    if (&q != &Quantities().front()) p.key = "off";
    if (&q != &Quantities().back()) p.x.label.clear();  // one x label under the stack
    stacked.panels.push_back(std::move(p));
  }
  figures.push_back(std::move(stacked));
  figures.push_back(TimeHistoryFigure(log, title, info.limits));
  return figures;
}

namespace {

std::vector<std::filesystem::path> Plot(const std::filesystem::path& run_dir,
                                        const std::filesystem::path& out_dir,
                                        const guidance::GuidanceSchedule* fallback,
                                        const PlotOptions& options) {
  const RunLog log = RunLog::Read(run_dir / "log.csv");
  RunInfo info;
  if (std::filesystem::exists(run_dir / "summary.json")) {
    info = ReadRunInfo(run_dir / "summary.json");
  } else {
    info.scene = run_dir.filename().string();
  }
  if (std::filesystem::exists(run_dir / "scene.toml")) {
    info.limits = ReadRunLimits(run_dir / "scene.toml");
  }
  const std::filesystem::path flown = run_dir / "schedule.csv";
  if (std::filesystem::exists(flown)) {
    return WriteFigures(out_dir, RunFigures(log, info, io::ReadScheduleCsv(flown)), options);
  }
  if (!fallback) throw InputError(flown, 0, "missing: the run's schedule is needed to plot it");
  // A run directory written before vtolsim recorded its schedule.
  info.nominal_label = "nominal (Table 3, assumed)";
  return WriteFigures(out_dir, RunFigures(log, info, *fallback), options);
}

}  // namespace

std::vector<std::filesystem::path> WriteRunPlots(const std::filesystem::path& run_dir,
                                                 const std::filesystem::path& out_dir,
                                                 const guidance::GuidanceSchedule& fallback,
                                                 const PlotOptions& options) {
  return Plot(run_dir, out_dir, &fallback, options);
}

std::vector<std::filesystem::path> WriteRunPlots(const std::filesystem::path& run_dir,
                                                 const std::filesystem::path& out_dir,
                                                 const PlotOptions& options) {
  return Plot(run_dir, out_dir, nullptr, options);
}

}  // namespace vtol::plot
