#include "plot/nominal_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "base/units.h"
#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

using Getter = std::function<double(const guidance::GuidancePoint&)>;

constexpr const char* kStoredLabel = "stored (Table 3)";
constexpr const char* kRangeLabel = "Range x [m]  (negative before touchdown)";

Style StoredStyle() {
  Style s = NominalStyle();
  s.point_type = 7;  // filled circles on the seven stored points
  s.point_size = 1.1;
  return s;
}

Series CurveOf(const guidance::GuidanceSchedule& schedule, const Getter& x, const Getter& y,
               const std::string& title, const Style& style) {
  Series s{title, {}, {}, style};
  for (const guidance::GuidancePoint& p : schedule.points()) {
    s.x.push_back(x(p));
    s.y.push_back(y(p));
  }
  return s;
}

// Which of a schedule's quantities a figure draws: its nominal path (z_n, V_xcn, V_zcn:
// Figures 5-6) or its gains (C_Vx, C_Vz: Figures 7-8), labelled apart.
enum class Drawn { kPath, kGains };

// The stored curve, and the synthesized one when there is one.
std::vector<Series> Curves(const guidance::GuidanceSchedule& stored,
                           const ScheduleCurve& synthesized, const Getter& x, const Getter& y,
                           Drawn drawn) {
  std::vector<Series> out;
  if (synthesized.schedule) {
    const std::string& label = drawn == Drawn::kPath && !synthesized.path_label.empty()
                                   ? synthesized.path_label
                                   : synthesized.label;
    out.push_back(CurveOf(*synthesized.schedule, x, y, label, OursStyle()));
  }
  out.push_back(CurveOf(stored, x, y, kStoredLabel, StoredStyle()));
  return out;
}

double RangeOf(const guidance::GuidancePoint& p) {
  return p.x_m;
}
double AltitudeOf(const guidance::GuidancePoint& p) {
  return -p.zn_m;
}
double SpeedOf(const guidance::GuidancePoint& p) {
  return std::hypot(p.vxcn_mps, p.vzcn_mps);
}

Range SpanOfX(const std::vector<Series>& series) {
  Range r{series.front().x.front(), series.front().x.front()};
  for (const Series& s : series) {
    for (const double x : s.x) {
      r.min = std::min(r.min, x);
      r.max = std::max(r.max, x);
    }
  }
  return r;
}

Figure OnePanel(const std::string& stem, Panel panel) {
  Figure f = Page(stem, "", 960, 640);
  f.panels.push_back(std::move(panel));
  return f;
}

Series PathSeries(const NominalPath& path, const std::vector<double>& x,
                  const std::vector<double>& y) {
  Style style = OursStyle();
  style.color = "#2e8b57";  // apart from the synthesized schedule's blue
  return {path.label, x, y, style};
}

Figure Trajectory(const guidance::GuidanceSchedule& stored, const ScheduleCurve& synthesized,
                  const NominalPath& path) {
  Panel p;
  p.title = "Nominal approach trajectory (TR-64 Figure 5)";
  p.x.label = kRangeLabel;
  p.x.secondary = SecondaryScale{"Range x [ft]", units::kFeetPerMetre};
  p.y.label = "Altitude h [m]";
  p.y.secondary = SecondaryScale{"Altitude h [ft]", units::kFeetPerMetre};
  p.series = Curves(stored, synthesized, RangeOf, AltitudeOf, Drawn::kPath);
  if (!path.x_m.empty()) p.series.push_back(PathSeries(path, path.x_m, path.h_m));
  p.x.range = SpanOfX(p.series);
  Range y = FitRange(p.series, 0.08, 10.0);
  p.y.range = Range{std::min(0.0, y.min), y.max};
  const guidance::GuidancePoint& first = stored.points().front();
  const guidance::GuidancePoint& last = stored.points().back();
  p.labels.push_back(DataLabel(first.x_m + 60, AltitudeOf(first) + 0.05 * y.max,
                               fmt::format("start of approach: {:.0f} m up, {:.0f} m/s level",
                                           AltitudeOf(first), first.vxcn_mps),
                               "left", 0.9));
  p.labels.push_back(DataLabel(last.x_m - 40, AltitudeOf(last) - 0.06 * y.max,
                               fmt::format("start-flare: {:.0f} m up", AltitudeOf(last)), "right",
                               0.9));
  return OnePanel("fig5_nominal_trajectory", std::move(p));
}

Figure SpeedAltitude(const guidance::GuidanceSchedule& stored, const ScheduleCurve& synthesized,
                     const NominalPath& path) {
  Panel p;
  p.title = "Nominal approach path, speed vs altitude (TR-64 Figure 6)";
  p.x.label = "Speed √(V_x^2 + V_z^2) [m/s]";
  p.x.secondary = SecondaryScale{"Speed [kts]", 1.0 / units::kMpsPerKnot};
  p.y.label = "Altitude h [m]";
  p.y.secondary = SecondaryScale{"Altitude h [ft]", units::kFeetPerMetre};
  // Altitude on the vertical axis, speed across, as the report's height-velocity chart.
  p.series = Curves(stored, synthesized, SpeedOf, AltitudeOf, Drawn::kPath);
  if (!path.x_m.empty()) p.series.push_back(PathSeries(path, path.speed_mps, path.h_m));
  double top_speed = 0;
  for (const Series& s : p.series)
    top_speed = std::max(top_speed, *std::max_element(s.x.begin(), s.x.end()));
  p.x.range = Range{0, std::max(30.0, 1.15 * top_speed)};
  const Range y = FitRange(p.series, 0.08, 10.0);
  p.y.range = Range{0, y.max};
  p.key = "top left";
  p.labels.push_back(GraphLabel(0.03, 0.06,
                                "The report's shaded dead-man (avoid) areas are not drawn: "
                                "TR-64 does not tabulate them.",
                                "left", 0.85));
  return OnePanel("fig6_speed_altitude", std::move(p));
}

Figure Gain(const guidance::GuidanceSchedule& stored, const ScheduleCurve& synthesized,
            bool downrange) {
  Panel p;
  p.title = downrange ? "Downrange velocity gain for approach to start-flare (TR-64 Figure 7)"
                      : "Vertical velocity gain for approach to start-flare (TR-64 Figure 8)";
  p.x.label = kRangeLabel;
  p.y.label = downrange ? "C_{V_x} [1/s]  (eq. 16)" : "C_{V_z} [1/s]  (eq. 17)";
  const Getter gain = downrange
                          ? Getter([](const guidance::GuidancePoint& q) { return q.cvx_per_s; })
                          : Getter([](const guidance::GuidancePoint& q) { return q.cvz_per_s; });
  p.series = Curves(stored, synthesized, RangeOf, gain, Drawn::kGains);
  p.x.range = SpanOfX(p.series);
  p.y.range = FitRange(p.series, 0.06, 0.01);
  p.key = downrange ? "bottom left" : "top left";
  p.zero_line = true;
  return OnePanel(downrange ? "fig7_gain_cvx" : "fig8_gain_cvz", std::move(p));
}

}  // namespace

std::vector<Figure> NominalFigures(const guidance::GuidanceSchedule& stored,
                                   const ScheduleCurve& synthesized, const NominalPath& path) {
  if (path.h_m.size() != path.x_m.size() || path.speed_mps.size() != path.x_m.size()) {
    throw std::invalid_argument("NominalPath: x, h and speed differ in length");
  }
  return {Trajectory(stored, synthesized, path), SpeedAltitude(stored, synthesized, path),
          Gain(stored, synthesized, true), Gain(stored, synthesized, false)};
}

std::vector<std::filesystem::path> WriteNominalPlots(const std::filesystem::path& out_dir,
                                                     const guidance::GuidanceSchedule& stored,
                                                     const ScheduleCurve& synthesized,
                                                     const NominalPath& path,
                                                     const PlotOptions& options) {
  return WriteFigures(out_dir, NominalFigures(stored, synthesized, path), options);
}

}  // namespace vtol::plot
