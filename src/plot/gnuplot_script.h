// Turns figures into one gnuplot script that writes each as PNG (pngcairo) and SVG. Pure:
// text in, text out, so the script can be tested without running gnuplot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plot/figure.h"

namespace vtol::plot {

// Where one figure's two files go (the caller picks temporary names and renames later).
struct FigureTarget {
  const Figure* figure = nullptr;
  std::filesystem::path png, svg;
};

// A complete script: the data of every series inline (gnuplot datablocks, defined once and
// drawn by both terminals), then each figure on pngcairo and on svg.
std::string GnuplotScript(const std::vector<FigureTarget>& targets);

// Text from outside (scene names, descriptions) made literal for gnuplot's enhanced-text
// mode, where _ ^ @ & ~ { } are markup.
std::string EscapeEnhanced(const std::string& text);

}  // namespace vtol::plot
