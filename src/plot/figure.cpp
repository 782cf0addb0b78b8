#include "plot/figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vtol::plot {

// Colours chosen to stay apart for the colour-blind and in greyscale: dark blue against
// black, and the report's values in grey.
Style OursStyle() {
  return {};
}

Style NominalStyle() {
  Style s;
  s.color = "#000000";
  s.width = 1.6;
  s.dash = 2;
  return s;
}

Style ReportStyle() {
  Style s;
  s.color = "#9a9a9a";
  s.width = 1.6;
  return s;
}

Style CategoryStyle(std::size_t index) {
  static constexpr std::array<const char*, 7> kColors = {"#1f5fa8", "#d55e00", "#009e73", "#cc79a7",
                                                         "#e69f00", "#56b4e9", "#000000"};
  Style s;
  s.color = kColors[index % kColors.size()];
  s.width = 1.8;
  s.dash = 1 + static_cast<int>(index / kColors.size()) % 4;
  return s;
}

Label DataLabel(double x, double y, std::string text, std::string align, double font_scale) {
  Label l;
  l.x = x;
  l.y = y;
  l.text = std::move(text);
  l.align = std::move(align);
  l.font_scale = font_scale;
  return l;
}

Label GraphLabel(double x, double y, std::string text, std::string align, double font_scale) {
  Label l = DataLabel(x, y, std::move(text), std::move(align), font_scale);
  l.graph_coordinates = true;
  return l;
}

std::string SignedFixed(double value, int decimals) {
  const double unit = std::pow(10.0, -decimals);
  if (std::abs(value) < 0.5 * unit) value = 0;
  return fmt::format("{:+.{}f}", value, decimals);
}

Figure Page(std::string stem, std::string title, int width_px, int height_px, int rows, int cols) {
  Figure f;
  f.stem = std::move(stem);
  f.title = std::move(title);
  f.width_px = width_px;
  f.height_px = height_px;
  f.rows = rows;
  f.cols = cols;
  return f;
}

Series BandSeries(std::string title, std::vector<double> x, std::vector<double> y_lower,
                  std::vector<double> y_upper, const std::string& color) {
  Style style;
  style.band = true;
  style.color = color;
  Series s{std::move(title), std::move(x), std::move(y_lower), style};
  s.y_upper = std::move(y_upper);
  return s;
}

Series VerticalLine(std::string title, double x, double y_from, double y_to, Style style) {
  return {std::move(title), {x, x}, {y_from, y_to}, std::move(style)};
}

Range FitRange(const std::vector<Series>& series, double pad_fraction, double min_span) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series) {
    for (const std::vector<double>* values : {&s.y, &s.y_upper}) {
      for (const double y : *values) {
        if (!std::isfinite(y)) continue;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
  }
  if (lo > hi) return {0, 1};
  const double pad = (hi - lo) * pad_fraction;
  lo -= pad;
  hi += pad;
  if (hi - lo < min_span) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
  }
  return {lo, hi};
}

}  // namespace vtol::plot
