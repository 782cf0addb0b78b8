// The plots of one run, as TR-64 Figures 9-23: altitude, downrange velocity and vertical
// velocity versus range, ours solid against the stored nominal dashed.
//
// Files written into the run directory (each as .png and .svg):
//   altitude  h [m] vs x [m]            (Figure Na)
//   vx        V_x [m/s] vs x [m]        (Figure Nb)
//   vz        V_z [m/s] vs x [m]        (Figure Nc; positive descending)
//   approach  the three stacked, one page per run
//   history   h, V_x, V_z, theta, q, delta_e, delta_c and the commands against time, the
//             limits as bands (time_history_plots.h)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "plot/report_figures.h"
#include "plot/run_limits.h"
#include "plot/run_log.h"
#include "sim/scene.h"

namespace vtol::plot {

// What the titles and notes say about a run, from its summary.json.
struct RunInfo {
  std::string scene;
  std::string description;  // gnuplot enhanced text: "dh_i" shows i as a subscript
  int report_run = 0;       // 0: not a run of Table 4
  std::string status;
  std::optional<double> terminal_x_m;
  std::optional<sim::TerminalErrors> ours, report;
  std::string nominal_label = "nominal (Table 3)";  // the schedule flown, as its legend says
  RunLimits limits;                                 // from the run's scene.toml; empty: no bands
};

// "Run 11: δh_i = +50 m", or the scene's name for a run outside Table 4, with the status
// when the run did not reach its stop.
std::string RunTitle(const RunInfo& info);

// Reads summary.json; throws InputError on a missing or malformed file.
RunInfo ReadRunInfo(const std::filesystem::path& summary_json);

// One quantity of a run against range (one panel of Figures 9-23), titled `caption` with
// the terminal error under it.
Figure RunQuantityFigure(const RunLog& log, const RunInfo& info,
                         const guidance::GuidanceSchedule& schedule, RunQuantity quantity,
                         std::string stem, const std::string& caption);

// The five figures of a run. The nominal is `schedule` (z_n, V_xcn, V_zcn linear in x, as
// the guidance used it) over the range the run flew.
std::vector<Figure> RunFigures(const RunLog& log, const RunInfo& info,
                               const guidance::GuidanceSchedule& schedule);

// Reads run_dir/log.csv, summary.json, scene.toml (the limits flown) and schedule.csv (the
// nominal the run flew, named as summary.json names it) and writes the figures into out_dir (the
// run directory's staging directory, see write_figures.h); returns the files written. A run
// directory without schedule.csv (written by an older vtolsim) is drawn against `fallback`. Throws
// InputError on a bad log or a missing gnuplot, and writes nothing then.
std::vector<std::filesystem::path> WriteRunPlots(const std::filesystem::path& run_dir,
                                                 const std::filesystem::path& out_dir,
                                                 const guidance::GuidanceSchedule& fallback,
                                                 const PlotOptions& options = {});
// The same, for a run directory that has its schedule.csv (as `vtolsim run` writes it).
std::vector<std::filesystem::path> WriteRunPlots(const std::filesystem::path& run_dir,
                                                 const std::filesystem::path& out_dir,
                                                 const PlotOptions& options = {});

}  // namespace vtol::plot
