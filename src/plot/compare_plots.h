// The plots of `vtolsim compare`: the same scene flown by each plant model (rigid body,
// point mass, ...). Left column: every model's values; right column: each model minus the
// first (the rigid body).
//
// Files (as .png and .svg) in the compare directory: compare (the approach: altitude, V_x
// and V_z against range, with the stored nominal) and, for a touchdown run, compare_time
// (the terminal phases: x, altitude, V_x and V_z against time from the nominal's hover).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "plot/run_log.h"

namespace vtol::plot {

// The models are found from compare.csv's columns h_<model>_m, vx_<model>_mps,
// vz_<model>_mps, and dh_/dvx_/dvz_<model> for the differences; x_m is the range grid.
// Throws InputError when there is no model column.
std::vector<Figure> CompareFigures(const RunLog& compare_csv, const std::string& scene,
                                   const guidance::GuidanceSchedule& schedule);

// The same from compare_time.csv: t_s is the time grid, and x_<model>_m, dx_<model>_m are
// there too.
std::vector<Figure> CompareTimeFigures(const RunLog& compare_time_csv, const std::string& scene);

// Reads dir/compare.csv, and dir/compare_time.csv when there (and the scene's name from
// dir/compare.json, when there) and writes out_dir/compare.png and .svg, and
// compare_time.png and .svg; returns the files written.
std::vector<std::filesystem::path> WriteComparePlots(const std::filesystem::path& dir,
                                                     const std::filesystem::path& out_dir,
                                                     const guidance::GuidanceSchedule& schedule,
                                                     const PlotOptions& options = {});

}  // namespace vtol::plot
