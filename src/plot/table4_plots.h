// The plots of `vtolsim table4`: our terminal errors beside the report's (a bar chart per
// error, run 24's off-scale bars clipped and labelled), a contact sheet per quantity of
// every run against range with the nominal, and each run's figures under the report's
// numbers and captions (report_figures.h: run 10 -> Figure 9 ... run 26 -> Figure 23).
//
// Files (each as .png and .svg): table4_errors; with logs, table4_altitude, table4_vx,
// table4_vz and fig09a, fig09b, fig09c ... fig23c (one per panel of each run with a log).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "plot/run_log.h"
#include "sim/scene.h"

namespace vtol::plot {

struct Table4Run {
  int run = 0;  // TR-64 run number
  std::string scene;
  std::string status;                       // "reached-stop" or why it stopped
  std::optional<sim::TerminalErrors> ours;  // absent when the run did not reach the stop
  std::optional<sim::TerminalErrors> report;
  std::optional<RunLog> log;  // for the contact sheet; absent: not drawn
};

// The runs of a `vtolsim table4 --json` file, without logs. Throws InputError.
std::vector<Table4Run> ReadTable4Json(const std::filesystem::path& path);

// The bar chart; when at least one run has a log, the three contact sheets and the
// report's figures of the runs with logs.
std::vector<Figure> Table4Figures(const std::vector<Table4Run>& runs,
                                  const guidance::GuidanceSchedule& schedule);

// Reads table4_json, attaches logs_by_scene[run.scene] where given, and writes the figures
// into out_dir; returns the files written.
std::vector<std::filesystem::path> WriteTable4Plots(
    const std::filesystem::path& out_dir, const std::filesystem::path& table4_json,
    const std::map<std::string, RunLog>& logs_by_scene, const guidance::GuidanceSchedule& schedule,
    const PlotOptions& options = {});

}  // namespace vtol::plot
