// Running the gnuplot program: the one place that starts a process for plotting.
#pragma once

#include <filesystem>
#include <string>

namespace vtol::plot {

struct PlotOptions {
  std::string gnuplot = "gnuplot";  // program name (looked up on PATH) or path
};

// Throws InputError, saying what to install, unless the program runs and has both the
// pngcairo and svg terminals. Costs one short gnuplot start (~20 ms); for failing fast
// before a long computation whose output is to be plotted.
void CheckGnuplot(const PlotOptions& options);

// Runs `gnuplot script` and returns what it printed (warnings, normally nothing). Throws
// InputError if the program cannot be started or lacks a terminal, std::runtime_error
// (quoting the end of its output) if it fails otherwise.
std::string RunGnuplotScript(const std::filesystem::path& script, const PlotOptions& options);

}  // namespace vtol::plot
