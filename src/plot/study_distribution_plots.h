// The spread of a study's outputs over its cases: histograms, the terminal errors against
// each other, and the touchdown points on the runway.
//
// Files (each as .png and .svg), in the study directory:
//   hist_terminal_dh, hist_terminal_dvx, hist_terminal_dvz  the terminal errors' histograms,
//   hist_touchdown_vz, hist_touchdown_vx, hist_touchdown_x  and the touchdown's (if any),
//                                                           with the mean and mean ± 3σ
//   scatter_dh_dvz    δh_f against δV_zf, a point per case
//   touchdown_points  touchdown x and sink rate, a point per case, with ±CEP50 and ±CEP95
//                     about the aim point
#pragma once

#include <optional>

#include "plot/figure.h"
#include "plot/study_files.h"
#include "plot/study_quantities.h"

namespace vtol::plot {

// Bars of the cases per bin of `output` (its finite values, cases.csv), and vertical lines
// at stats.json's mean and mean ± 3 sd; none when no case has the output.
std::optional<Figure> HistogramFigure(const StudyFiles& study, const StudyOutput& output);

// δh_f against δV_zf, with their correlation; none when no case has both.
std::optional<Figure> TerminalScatterFigure(const StudyFiles& study);

// Each case's touchdown point x against its sink rate, coloured by outcome, over bands at
// aim ± CEP50 and aim ± CEP95 (stats.json); none when no case touched down.
std::optional<Figure> TouchdownPointsFigure(const StudyFiles& study);

}  // namespace vtol::plot
