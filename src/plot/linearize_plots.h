// The figures of `vtolsim linearize` (docs/LINEARIZE.md): a Bode plot of each FCS loop
// broken at its control (|L| and arg L against frequency, the crossovers and margins marked)
// and the closed loops' eigenvalues along the nominal, coloured by range.
//
// Files (each as .png and .svg): bode_vx, bode_vz, root_locus.
#pragma once

#include <filesystem>
#include <vector>

#include "analysis/linearization.h"
#include "plot/figure.h"
#include "plot/gnuplot_process.h"

namespace vtol::plot {

Figure BodeFigure(const std::string& stem, const std::string& loop_name,
                  const analysis::LoopAnalysis& loop);
Figure RootLocusFigure(const std::vector<analysis::Station>& stations);

std::vector<std::filesystem::path> WriteLinearizationPlots(
    const std::filesystem::path& out_dir, const analysis::Linearization& lin,
    const std::vector<analysis::Station>& stations, const PlotOptions& options = {});

}  // namespace vtol::plot
