// The figures of a study directory (`vtolsim sweep`, `vtolsim merge`; docs/STUDIES.md), each
// titled with the spec's name and the number of cases:
//   the spread of the outputs (plot/study_distribution_plots.h): hist_terminal_dh,
//     hist_terminal_dvx, hist_terminal_dvz, scatter_dh_dvz, and for cases flown to
//     touchdown hist_touchdown_vz, hist_touchdown_vx, hist_touchdown_x, touchdown_points;
//   the envelope against range (plot/study_envelope_plots.h): envelope, envelope_errors;
//   for a grid (plot/study_grid_plots.h): grid_terminal, and grid_touchdown.
// Drawn from the directory's files alone, so a merge draws the sweep's figures byte for byte.
#pragma once

#include <filesystem>
#include <vector>

#include "plot/figure.h"
#include "plot/gnuplot_process.h"
#include "plot/study_files.h"

namespace vtol::plot {

// Every figure the study has data for.
std::vector<Figure> StudyFigures(const StudyFiles& study);

// Reads study_dir (plot/study_files.h) and writes its figures into out_dir (the directory's
// staging directory, see write_figures.h); returns the files written. Throws InputError on a
// missing or malformed file or a missing gnuplot, and writes nothing then.
std::vector<std::filesystem::path> WriteStudyPlots(const std::filesystem::path& study_dir,
                                                   const std::filesystem::path& out_dir,
                                                   const PlotOptions& options = {});

}  // namespace vtol::plot
