// Several runs on one set of axes: `vtolsim plot A B C --out DIR`, and the plant models of
// `vtolsim compare` (compare_plots.h draws its panels with OverlayPanel). One colour per
// curve (Okabe-Ito, the first our house blue), one legend entry per curve under the panels.
//
// Files (each as .png and .svg) in DIR:
//   overlay          h, V_x, V_z against range (Figures 9-23's axes), the nominal dashed
//                    when every run flew the same schedule
//   overlay_history  h, theta, V_x, q, V_z, delta_e, delta_c against time, the sticks' travel
//                    as bands (time_history_plots.h) when every run shares it
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "plot/run_limits.h"
#include "plot/run_log.h"

namespace vtol::plot {

// The index-th curve of an overlay.
Style OverlayStyle(std::size_t index);

// A panel of curves[i] drawn in OverlayStyle(first_style + i) over `x`, after `reference`
// (the nominal, dashed, when given); its y range fitted to all of them, at least min_span
// tall. The panel's own legend is off: the figure's (OverlayLegend) names the curves once.
Panel OverlayPanel(std::string title, Axis x, std::string y_label, std::vector<Series> curves,
                   double min_span, const std::optional<Series>& reference = std::nullopt,
                   std::size_t first_style = 0);

// The figure's legend: the reference (when given), then one entry per name in its style.
std::vector<Series> OverlayLegend(const std::vector<std::string>& names,
                                  const std::optional<Series>& reference = std::nullopt);

// One run of an overlay: its legend entry, its log and the limits it flew (the sticks'
// travel is drawn as bands when every run shares it).
struct OverlayRun {
  std::string name;
  RunLog log;
  RunLimits limits{};
};

// The two figures. `nominal` (may be null: none drawn) is the schedule every run flew,
// drawn over the range they flew up to its end.
std::vector<Figure> OverlayFigures(const std::vector<OverlayRun>& runs,
                                   const guidance::GuidanceSchedule* nominal,
                                   const std::string& nominal_label);

// Reads each run directory's log.csv, summary.json (its scene's name, the legend entry;
// the directory's name when there is none), scene.toml (its limits) and schedule.csv, and writes
// the figures into out_dir; returns the files written. Throws InputError naming the directory when
// one is not a run directory (no log.csv), e.g. a compare or study directory.
std::vector<std::filesystem::path> WriteOverlayPlots(
    const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out_dir,
    const PlotOptions& options = {});

}  // namespace vtol::plot
