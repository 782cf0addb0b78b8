#include "plot/time_history_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/log_schema.h"

namespace vtol::plot {
namespace {

namespace column = base::log_column;

constexpr std::size_t kMaxPoints = 1500;  // per curve, as the range plots
constexpr const char* kTimeLabel = "Time t [s]";

Style CommandStyle() {
  Style s;
  s.color = "#d55e00";  // Okabe-Ito vermilion: apart from our blue and the nominal's black
  s.width = 1.4;
  return s;
}

Style BandStyle() {
  Style s;
  s.band = true;
  s.color = kLimitBandColor;
  return s;
}

struct Trace {
  std::string_view column;
  Style style;
};

// One panel: its traces, and the limits drawn as bands.
struct Quantity {
  std::string name;        // panel title
  std::string axis_label;  // with units
  std::vector<Trace> traces;
  std::optional<Range> limits;
  std::string_view limited_column;  // the trace held by the limits
  const char* unit;
  bool always_show_limits;  // a stick's whole travel is its natural scale; a command's
                            // bound only when the command comes near it
  double min_span;
};

Series TraceSeries(const RunLog& log, const std::vector<std::size_t>& rows, const Trace& trace) {
  const std::vector<double>& t = log.Column(column::t_s);
  const std::vector<double>& y = log.Column(trace.column);
  Series s{"", {}, {}, trace.style};
  for (const std::size_t i : rows) {
    s.x.push_back(t[i]);
    s.y.push_back(y[i]);
  }
  return s;
}

// "at 0 cm for 96.0 s", or empty when the trace never reached a limit.
std::string LimitNote(const RunLog& log, const Quantity& q) {
  if (!q.limits) return "";
  const std::vector<double>& t = log.Column(column::t_s);
  const std::vector<double>& y = log.Column(q.limited_column);
  std::string note;
  for (const auto& [bound, below] : {std::pair{q.limits->min, true}, {q.limits->max, false}}) {
    const double seconds = SecondsAtLimit(t, y, bound, below);
    if (seconds <= 0) continue;
    note += fmt::format("{}at {:.4g} {} for {:.1f} s", note.empty() ? "" : ", ", bound, q.unit,
                        seconds);
  }
  return note;
}

Panel QuantityPanel(const RunLog& log, const std::vector<std::size_t>& rows, const Quantity& q) {
  Panel p;
  p.x.label = kTimeLabel;
  p.y.label = q.axis_label;
  const std::vector<double>& t = log.Column(column::t_s);
  p.x.range = Range{t.front(), t.back()};
  for (const Trace& trace : q.traces) p.series.push_back(TraceSeries(log, rows, trace));
  FitWithLimitBands(p, q.limits, q.always_show_limits, q.min_span);
  const std::string note = LimitNote(log, q);
  p.title = note.empty() ? q.name : q.name + " — " + note;
  return p;
}

}  // namespace

void FitWithLimitBands(Panel& p, const std::optional<Range>& limits, bool always_show_limits,
                       double min_span) {
  Range y = FitRange(p.series, 0, 0);
  if (limits) {
    const double reach = std::max(y.max - y.min, min_span);
    for (const double bound : {limits->min, limits->max}) {
      if (always_show_limits || (bound >= y.min - reach && bound <= y.max + reach)) {
        y.min = std::min(y.min, bound);
        y.max = std::max(y.max, bound);
      }
    }
  }
  // Padded, so a band beyond a limit in view always has some depth.
  const double pad = 0.08 * std::max(y.max - y.min, min_span);
  y = Range{y.min - pad, y.max + pad};
  if (y.max - y.min < min_span) {
    const double mid = 0.5 * (y.min + y.max);
    y = Range{mid - 0.5 * min_span, mid + 0.5 * min_span};
  }
  p.y.range = y;
  if (!limits || !p.x.range) return;
  // Drawn first, so the traces lie on top of the bands' edges.
  const std::vector<double> ends = {p.x.range->min, p.x.range->max};
  std::vector<Series> bands;
  if (limits->min > y.min && limits->min < y.max) {
    bands.push_back(
        BandSeries("", ends, {y.min, y.min}, {limits->min, limits->min}, kLimitBandColor));
  }
  if (limits->max > y.min && limits->max < y.max) {
    bands.push_back(
        BandSeries("", ends, {limits->max, limits->max}, {y.max, y.max}, kLimitBandColor));
  }
  p.series.insert(p.series.begin(), bands.begin(), bands.end());
}

double SecondsAtLimit(const std::vector<double>& t_s, const std::vector<double>& values,
                      double bound, bool below) {
  // The log's numbers are printed to about 9 digits: a value on the stop reads as the bound
  // to that precision.
  const double tolerance = 1e-7 * std::max(1.0, std::abs(bound));
  double seconds = 0;
  for (std::size_t i = 0; i + 1 < t_s.size() && i + 1 < values.size(); ++i) {
    const bool at = below ? values[i] <= bound + tolerance : values[i] >= bound - tolerance;
    if (at) seconds += t_s[i + 1] - t_s[i];
  }
  return seconds;
}

Figure TimeHistoryFigure(const RunLog& log, const std::string& title, const RunLimits& limits) {
  const std::vector<std::size_t> rows = ThinnedRows(log.rows(), kMaxPoints);
  const Style ours = OursStyle();
  const std::vector<Quantity> quantities = {
      {"Altitude",
       "h [m]",
       {{column::hn_m, NominalStyle()}, {column::h_m, ours}},
       std::nullopt,
       {},
       "m",
       false,
       10.0},
      {"Pitch attitude",
       "θ [deg]  (nose up +)",
       {{column::theta_deg, ours}},
       std::nullopt,
       {},
       "deg",
       false,
       2.0},
      {"Downrange velocity and its command (eq. 16)",
       "V_x, V_{x_c} [m/s]",
       {{column::vxc_mps, CommandStyle()}, {column::vx_mps, ours}},
       limits.vxc_mps,
       column::vxc_mps,
       "m/s",
       false,
       1.0},
      {"Pitch rate", "q [deg/s]", {{column::q_dps, ours}}, std::nullopt, {}, "deg/s", false, 1.0},
      {"Vertical velocity and its command (eq. 17)",
       "V_z, V_{z_c} [m/s]  (+ descending)",
       {{column::vzc_mps, CommandStyle()}, {column::vz_mps, ours}},
       limits.vzc_mps,
       column::vzc_mps,
       "m/s",
       false,
       1.0},
      {"Longitudinal stick (eqs. 30-31)",
       "δ_e [cm]  (+ nose down)",
       {{column::de_cm, ours}},
       limits.longitudinal_cm,
       column::de_cm,
       "cm",
       true,
       1.0},
      {"Collective stick (eq. 32)",
       "δ_c [cm]  (+ up)",
       {{column::dc_cm, ours}},
       limits.collective_cm,
       column::dc_cm,
       "cm",
       true,
       1.0}};
  Figure fig = Page("history", title + " — time histories", 1400, 1500, 4, 2);
  for (const Quantity& q : quantities) fig.panels.push_back(QuantityPanel(log, rows, q));
  // The page's legend, in the free cell after the last panel.
  fig.legend.push_back({"vtolsim", {}, {}, ours, true});
  fig.legend.push_back({"nominal h_n (the log's hn\\_m)", {}, {}, NominalStyle(), true});
  fig.legend.push_back({"commands V_{x_c}, V_{z_c} (bounded)", {}, {}, CommandStyle(), true});
  fig.legend.push_back({"beyond a limit: the vehicle's control travel, the command bounds",
                        {},
                        {},
                        BandStyle(),
                        true});
  return fig;
}

}  // namespace vtol::plot
