// TR-64 Figures 5-8 from guidance schedules: the nominal approach (altitude vs range), the
// same path as speed vs altitude, and the feedback gains C_Vx, C_Vz vs range. The stored
// schedule (Table 3) is drawn dashed with its points marked; a second schedule (the
// synthesized one: its gains from eqs. 14, 18-19) is drawn solid beside it.
//
// Files (each as .png and .svg): fig5_nominal_trajectory, fig6_speed_altitude,
// fig7_gain_cvx, fig8_gain_cvz.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"

namespace vtol::plot {

// A schedule to draw and its legend entries: `label` beside its gains (Figures 7-8),
// `path_label` (when given) beside its nominal path (Figures 5-6). A synthesized schedule's
// gains come from the Riccati equation (eq. 14) and eqs. 18-19; its path does not: it is
// the nominal trajectory at the schedule's points, so it takes a label of its own.
struct ScheduleCurve {
  const guidance::GuidanceSchedule* schedule = nullptr;
  std::string label;
  std::string path_label{};
};

// A whole nominal path sampled in time (e.g. guidance::NominalTrajectory::AtTime through
// flare, hover and vertical descent, which a range-indexed schedule cannot hold), for
// Figures 5 and 6. Equal lengths; empty: none.
struct NominalPath {
  std::string label;
  std::vector<double> x_m, h_m, speed_mps;
};

// `stored` is drawn as Table 3; `synthesized` (schedule may be null: none) and `path`
// (may be empty) solid beside it.
std::vector<Figure> NominalFigures(const guidance::GuidanceSchedule& stored,
                                   const ScheduleCurve& synthesized = {},
                                   const NominalPath& path = {});

std::vector<std::filesystem::path> WriteNominalPlots(const std::filesystem::path& out_dir,
                                                     const guidance::GuidanceSchedule& stored,
                                                     const ScheduleCurve& synthesized = {},
                                                     const NominalPath& path = {},
                                                     const PlotOptions& options = {});

}  // namespace vtol::plot
