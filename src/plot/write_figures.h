// Writes figures through one gnuplot run, all or nothing.
#pragma once

#include <filesystem>
#include <vector>

#include "plot/figure.h"
#include "plot/gnuplot_process.h"

namespace vtol::plot {

// Writes out_dir/<stem>.png and out_dir/<stem>.svg for every figure (creating out_dir) and
// returns their paths. out_dir is meant to be an output set's staging directory
// (base/output_set.h), which puts the files in place; on failure the files this call wrote
// are removed. Each file is checked complete (a PNG ends with its IEND chunk, an SVG with
// </svg>), since gnuplot does not report a full disk. Throws InputError when gnuplot is
// missing (see gnuplot_process.h), base::OutputFailed when a file is incomplete.
std::vector<std::filesystem::path> WriteFigures(const std::filesystem::path& out_dir,
                                                const std::vector<Figure>& figures,
                                                const PlotOptions& options);

}  // namespace vtol::plot
