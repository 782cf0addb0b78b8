// A figure as plain data: panels of (x, y) series with axes, legend and labels. The figure
// builders (run_plots, table4_plots, nominal_plots, trim_plots) fill these in as pure
// functions; gnuplot_script turns them into gnuplot commands. Nothing here draws.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vtol::plot {

// How a series is drawn. The house style: our simulation solid, the nominal (or the
// report's values) dashed or grey, so the two are told apart in colour and in print.
struct Style {
  std::string color = "#1f5fa8";  // gnuplot "#rrggbb"
  double width = 2.0;             // line width, in gnuplot's units (~1 px at 1.0)
  int dash = 1;                   // gnuplot dashtype: 1 solid, 2 dashed, 3 short dashes
  bool lines = true;              // connect the points
  int point_type = 0;             // gnuplot pointtype; 0 means no markers
  double point_size = 1.0;
  bool bars = false;  // boxes of width bar_width centred on x
  double bar_width = 0.4;
  bool band = false;  // the area between y and Series::y_upper filled in `color`, no border
};

// Our simulation; the stored nominal; the report's printed values.
Style OursStyle();
Style NominalStyle();
Style ReportStyle();
// The index-th of several like curves (a grid's lines): Okabe-Ito colours, which stay apart
// for the colour-blind, then the same colours dashed.
Style CategoryStyle(std::size_t index);

struct Series {
  std::string title;         // legend entry; empty: not in the legend
  std::vector<double> x, y;  // equal lengths; a non-finite value breaks the line
  Style style;
  bool key_only = false;          // no data, only a legend entry (e.g. "dashed: extrapolated")
  std::vector<double> y_upper{};  // style.band: the band's upper edge, as long as y
};

struct Range {
  double min = 0, max = 0;
};

// A second scale on the opposite side of an axis: value_secondary = value * factor
// (e.g. metres on the left, feet on the right).
struct SecondaryScale {
  std::string label;
  double factor = 1.0;
};

struct Axis {
  std::string label;  // with units, e.g. "Range x [m]"; gnuplot enhanced text (V_x, {/Symbol d})
  std::optional<Range> range;                        // autoscaled when absent
  std::vector<std::pair<double, std::string>> tics;  // explicit tic labels; empty: automatic
  std::optional<SecondaryScale> secondary;
  bool log_scale = false;  // logarithmic (a Bode plot's frequency); values must be > 0
};

// Text placed on a panel, in the units of its axes (first) or as fractions (graph).
struct Label {
  double x = 0, y = 0;
  std::string text;
  bool graph_coordinates = false;  // true: x, y in [0, 1] of the plotting area
  std::string align = "left";      // left, center, right
  double font_scale = 1.0;
  double rotate_deg = 0;  // counter-clockwise
  std::string color;      // "#rrggbb"; empty: black
};

// Text at (x, y) in the units of the panel's axes, or as fractions of its plotting area.
Label DataLabel(double x, double y, std::string text, std::string align = "left",
                double font_scale = 1.0);
Label GraphLabel(double x, double y, std::string text, std::string align = "left",
                 double font_scale = 1.0);

struct Panel {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<Label> labels;
  std::string key = "top right";  // gnuplot "set key" position; "off" hides the legend
  bool zero_line = false;         // a thin line at y = 0
};

// One figure, written as <stem>.png and <stem>.svg of width x height pixels.
struct Figure {
  std::string stem;
  std::string title;  // above all panels; empty: none
  int width_px = 960, height_px = 640;
  int rows = 1, cols = 1;  // multiplot layout, filled row by row
  std::vector<Panel> panels;
  double font_scale = 1.0;     // smaller for contact sheets
  bool fixed_margins = false;  // the same left and right margins in every panel, so
                               // stacked panels share one x scale on the page
  // One legend for the whole figure, in a row under the panels (key_only entries); when
  // given, the panels' own legends are off and every panel has the same size.
  std::vector<Series> legend;
};

// "+0.40": a signed number with `decimals` places, without "-0.00" for a value that
// rounds to zero.
std::string SignedFixed(double value, int decimals);

// A figure of rows x cols panels (added by the caller) on a page of the given size.
Figure Page(std::string stem, std::string title, int width_px, int height_px, int rows = 1,
            int cols = 1);

// A band from y_lower to y_upper along x (e.g. a percentile range), filled in `color`.
Series BandSeries(std::string title, std::vector<double> x, std::vector<double> y_lower,
                  std::vector<double> y_upper, const std::string& color);

// A vertical line at x from y_from to y_to.
Series VerticalLine(std::string title, double x, double y_from, double y_to, Style style);

// The smallest range holding every finite y (and band edge) of `series`, padded by pad_fraction of
// its span on each side and widened (about its centre) to at least min_span, so a nearly flat curve
// is not magnified into noise. {0, 1} if there is no finite value.
Range FitRange(const std::vector<Series>& series, double pad_fraction, double min_span);

}  // namespace vtol::plot
