// Writes figures to disk through one gnuplot run, all or nothing.
#pragma once

#include <filesystem>
#include <vector>

#include "plot/figure.h"
#include "plot/gnuplot_process.h"

namespace vtol::plot {

// Writes out_dir/<stem>.png and out_dir/<stem>.svg for every figure (creating out_dir) and
// returns their paths. Everything is drawn under temporary names first and renamed only
// once gnuplot has succeeded, so on failure no new file appears. Throws InputError when
// gnuplot is missing (see gnuplot_process.h).
std::vector<std::filesystem::path> WriteFigures(const std::filesystem::path& out_dir,
                                                const std::vector<Figure>& figures,
                                                const PlotOptions& options);

}  // namespace vtol::plot
