// A grid study (spec.toml has [grid]): its outputs against the first grid key, a line per
// value of the second; a point is the mean of the cases there (the `runs` Monte Carlo cases
// of the grid point, and the points of any further grid keys).
//
// Files (each as .png and .svg), in the study directory:
//   grid_terminal   δh_f, δV_xf and δV_zf against the first grid key
//   grid_touchdown  the touchdown's sink rate, downrange speed and point (if any)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/figure.h"
#include "plot/study_files.h"
#include "plot/study_quantities.h"

namespace vtol::plot {

// A panel per output, stacked; none for a study without a grid.
std::optional<Figure> GridFigure(const StudyFiles& study, const std::vector<StudyOutput>& outputs,
                                 const std::string& stem);

}  // namespace vtol::plot
