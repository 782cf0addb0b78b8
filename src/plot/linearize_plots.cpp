#include "plot/linearize_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

Style ResponseStyle() {
  Style s = OursStyle();
  s.width = 2.2;
  return s;
}

Style GuideStyle() {
  Style s = NominalStyle();
  s.color = "#707070";
  s.width = 1.2;
  return s;
}

Style MarginStyle() {
  Style s;
  s.color = "#c0392b";
  s.width = 1.4;
  s.dash = 3;
  return s;
}

Series HorizontalLine(double y, double x0, double x1, Style style) {
  return {"", {x0, x1}, {y, y}, style};
}

// One panel of a Bode plot: y against the response's frequencies on a log axis.
Panel BodePanel(std::string title, std::string y_label, const analysis::FrequencyResponse& r,
                const std::vector<double>& y) {
  Panel p;
  p.title = std::move(title);
  p.x = {"Frequency ω [rad/s]", Range{r.w_radps.front(), r.w_radps.back()}, {}, std::nullopt, true};
  p.y.label = std::move(y_label);
  p.key = "off";
  p.series.push_back({"", r.w_radps, y, ResponseStyle()});
  return p;
}

// The colour of station i of n, from the approach's start (blue) to start-flare (red).
std::string StationColor(std::size_t i, std::size_t n) {
  const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
  auto mix = [t](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * t)); };
  return fmt::format("#{:02x}{:02x}{:02x}", mix(0x1f, 0xc0), mix(0x5f, 0x39), mix(0xa8, 0x2b));
}

// The eigenvalues of every station, in its colour; `zoom` the part of the plane shown.
Panel LocusPanel(const std::string& title, const std::vector<analysis::Station>& stations,
                 std::vector<analysis::Mode> analysis::Station::*modes,
                 std::optional<std::pair<Range, Range>> zoom = std::nullopt) {
  Panel p;
  p.title = title;
  p.x.label = "Re λ [1/s]";
  p.y.label = "Im λ [rad/s]";
  p.key = "off";
  p.zero_line = true;
  if (zoom) {
    p.x.range = zoom->first;
    p.y.range = zoom->second;
  }
  for (std::size_t i = 0; i < stations.size(); ++i) {
    Series s{"", {}, {}, {}};
    s.style.lines = false;
    s.style.point_type = 7;
    s.style.point_size = 0.8;
    s.style.color = StationColor(i, stations.size());
    for (const analysis::Mode& m : stations[i].*modes) {
      s.x.push_back(m.eigenvalue.real());
      s.y.push_back(m.eigenvalue.imag());
      if (m.oscillatory()) {
        s.x.push_back(m.eigenvalue.real());
        s.y.push_back(-m.eigenvalue.imag());
      }
    }
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace

Figure BodeFigure(const std::string& stem, const std::string& loop_name,
                  const analysis::LoopAnalysis& loop) {
  const analysis::FrequencyResponse& r = loop.response;
  const analysis::LoopMargins& m = loop.margins;
  Figure f = Page(stem,
                  fmt::format("{} loop broken at {}: return ratio L(jω), the other loop closed, "
                              "guidance held",
                              loop_name, analysis::Info(loop.broken_at).symbol),
                  960, 900, 2, 1);
  f.fixed_margins = true;
  const double w0 = r.w_radps.front(), w1 = r.w_radps.back();

  Panel mag = BodePanel("Magnitude", "|L| [dB]", r, r.magnitude_db);
  mag.series.push_back(HorizontalLine(0, w0, w1, GuideStyle()));
  Panel phase = BodePanel("Phase", "arg L [deg]", r, r.phase_deg);
  const auto [lo, hi] = std::minmax_element(r.phase_deg.begin(), r.phase_deg.end());
  for (double line = -180 + 360 * std::floor((*lo + 180) / 360); line <= *hi; line += 360) {
    if (line >= *lo) phase.series.push_back(HorizontalLine(line, w0, w1, GuideStyle()));
  }
  phase.y.range = FitRange(phase.series, 0.08, 90);
  mag.y.range = FitRange(mag.series, 0.08, 20);

  // Each margin where it is read: the gain margin on |L| at the phase crossover, the phase
  // margin on arg L at the gain crossover.
  if (const auto gm = m.gain_margin()) {
    mag.title += fmt::format(": gain margin {:+.1f} dB at {:.3g} rad/s", gm->margin, gm->w_radps);
    if (gm->w_radps > 0) {  // a crossover at w = 0 is off the log axis
      mag.series.push_back(
          VerticalLine("", gm->w_radps, mag.y.range->min, mag.y.range->max, MarginStyle()));
    }
  } else {
    mag.title += ": no phase crossover, the gain margin is unbounded";
  }
  if (const auto pm = m.phase_margin()) {
    phase.title += fmt::format(": phase margin {:+.1f}° at {:.3g} rad/s", pm->margin, pm->w_radps);
    phase.series.push_back(
        VerticalLine("", pm->w_radps, phase.y.range->min, phase.y.range->max, MarginStyle()));
  } else {
    phase.title += ": no gain crossover";
  }
  f.panels = {std::move(mag), std::move(phase)};
  return f;
}

Figure RootLocusFigure(const std::vector<analysis::Station>& stations) {
  Figure f =
      Page("root_locus", "Closed-loop eigenvalues along the nominal approach, coloured by range",
           1200, 1160, 2, 2);
  // Below, the slow modes (the speed and integrator modes and the guidance's) enlarged.
  const std::pair<Range, Range> slow{{-0.6, 0.1}, {-0.35, 0.35}};
  for (const auto& zoom : {std::optional<std::pair<Range, Range>>{}, std::optional(slow)}) {
    const std::string near = zoom ? ", near the origin" : "";
    f.panels.push_back(LocusPanel("Airframe + FCS, guidance held" + near, stations,
                                  &analysis::Station::fcs_loop, zoom));
    f.panels.push_back(LocusPanel("Airframe + FCS + guidance" + near, stations,
                                  &analysis::Station::guidance_loop, zoom));
  }
  // The legend: a few of the stations' ranges in their colours.
  const std::size_t n = stations.size();
  for (std::size_t k = 0; k < 5 && n > 0; ++k) {
    const std::size_t i = (n - 1) * k / 4;
    Series entry{fmt::format("x = {:.0f} m", stations[i].x_m), {}, {}, {}, true};
    entry.style.lines = false;
    entry.style.point_type = 7;
    entry.style.color = StationColor(i, n);
    f.legend.push_back(std::move(entry));
    if (n == 1) break;
  }
  return f;
}

std::vector<std::filesystem::path> WriteLinearizationPlots(
    const std::filesystem::path& out_dir, const analysis::Linearization& lin,
    const std::vector<analysis::Station>& stations, const PlotOptions& options) {
  return WriteFigures(out_dir,
                      {BodeFigure("bode_vx", "V_x", lin.vx_loop),
                       BodeFigure("bode_vz", "V_z", lin.vz_loop), RootLocusFigure(stations)},
                      options);
}

}  // namespace vtol::plot
