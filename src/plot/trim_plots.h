// TR-64 Figures B-1..B-4: the trim values, fuel flow and stability derivatives of Tables
// B-II..B-IV against forward speed, one curve per rate of descent, in the report's units
// (kts, deg, in, lb/hr, ft/s^2 ...). The report's extrapolated points (beyond 80 kts at
// +-1500 ft/min, marked * in B-III and B-IV) are drawn dashed.
//
// Files (each as .png and .svg): figB1_trim, figB2_axial_force, figB3_normal_force,
// figB4_pitching_moment.
#pragma once

#include <filesystem>
#include <vector>

#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "tables/trim_table.h"

namespace vtol::plot {

std::vector<Figure> TrimFigures(const tables::TrimTable& table);

std::vector<std::filesystem::path> WriteTrimPlots(const std::filesystem::path& out_dir,
                                                  const tables::TrimTable& table,
                                                  const PlotOptions& options = {});

}  // namespace vtol::plot
