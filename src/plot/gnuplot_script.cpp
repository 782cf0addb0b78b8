#include "plot/gnuplot_script.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace vtol::plot {
namespace {

constexpr double kBaseFontPt = 11.0;
constexpr const char* kFont = "DejaVu Sans";
constexpr const char* kGridColor = "#d9d9d9";

// A gnuplot double-quoted string: backslash, quote and newline escaped.
std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Number(double v) {
  return std::isfinite(v) ? fmt::format("{:.7g}", v) : "NaN";
}

std::string FontSpec(double scale) {
  return Quote(fmt::format("{},{:.1f}", kFont, kBaseFontPt * scale));
}

std::string BlockName(std::size_t figure, std::size_t panel, std::size_t series) {
  return fmt::format("$f{}p{}s{}", figure, panel, series);
}

void AppendDatablock(std::string& out, const std::string& name, const Series& s) {
  if (s.x.size() != s.y.size() || (s.style.band && s.y_upper.size() != s.y.size())) {
    throw std::logic_error("plot series '" + s.title + "' has x and y of different lengths");
  }
  out += name + " << EOD\n";
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    out += Number(s.x[i]) + ' ' + Number(s.y[i]);
    if (s.style.bars) out += ' ' + Number(s.style.bar_width);
    if (s.style.band) out += ' ' + Number(s.y_upper[i]);
    out += '\n';
  }
  out += "EOD\n";
}

// A 1, 2 or 5 times a power of ten giving about six intervals over `span`.
double NiceStep(double span) {
  if (!(span > 0)) return 1;
  const double raw = span / 6;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10 * decade;
}

std::string RangeText(const std::optional<Range>& r) {
  return r ? fmt::format("[{}:{}]", Number(r->min), Number(r->max)) : "[*:*]";
}

std::string TicsText(const std::vector<std::pair<double, std::string>>& tics) {
  std::string out = "(";
  for (std::size_t i = 0; i < tics.size(); ++i) {
    out += (i ? ", " : "") + Quote(tics[i].second) + ' ' + Number(tics[i].first);
  }
  return out + ")";
}

// The settings every panel starts from, so nothing leaks from the previous panel.
void AppendPanelReset(std::string& out, bool page_layout) {
  out +=
      "unset label; unset x2tics; unset y2tics; unset x2label; unset y2label\n"
      "unset logscale; unset link x2; unset link y2; unset xzeroaxis\n"
      "set xtics autofreq nomirror out; set ytics autofreq nomirror out; set mxtics; set mytics\n";
  if (!page_layout) out += "set lmargin; set rmargin; set tmargin; set bmargin\n";
  out += fmt::format("set grid xtics ytics lt 1 lc rgb {} lw 1 dt 1\n", Quote(kGridColor));
}

void AppendAxis(std::string& out, const char* name, const Axis& axis, double font_scale) {
  out += fmt::format("set {}label {} font {}\n", name, Quote(axis.label), FontSpec(font_scale));
  out += fmt::format("set {}range {}\n", name, RangeText(axis.range));
  if (axis.log_scale) out += fmt::format("set logscale {} 10\n", name);
  if (!axis.tics.empty()) {
    out += fmt::format("set {}tics {} nomirror out\n", name, TicsText(axis.tics));
  }
  if (axis.secondary) {
    // The opposite border's tics show the same axis in other units (m and ft, m/s and kts).
    const double f = axis.secondary->factor;
    out += fmt::format("set link {}2 via {}*{} inverse {}/{}\n", name, name, Number(f), name,
                       Number(f));
    // gnuplot's automatic tics on a linked axis sit under the primary's; a nice step of
    // the secondary's own span gives round numbers there.
    const std::string step =
        axis.range
            ? fmt::format(" {}", Number(NiceStep(std::abs(axis.range->max - axis.range->min) * f)))
            : std::string();
    out += fmt::format("set {}2tics{} nomirror out; set {}2label {} font {}\n", name, step, name,
                       Quote(axis.secondary->label), FontSpec(font_scale));
  }
}

std::string SeriesSpec(const std::string& block, const Series& s, bool titled = true) {
  const Style& st = s.style;
  std::string spec = block;
  const char* columns =
      block == "keyentry" ? "" : (st.bars || st.band ? " using 1:2:3" : " using 1:2");
  if (st.band) {
    spec += fmt::format("{} with filledcurves fc rgb {} fs solid 1.0 noborder", columns,
                        Quote(st.color));
  } else if (st.bars) {
    spec += fmt::format("{} with boxes fs solid 0.85 border lc rgb {} lc rgb {}", columns,
                        Quote("#404040"), Quote(st.color));
  } else {
    const char* with = st.lines ? (st.point_type ? "linespoints" : "lines") : "points";
    spec += fmt::format("{} with {} lc rgb {} lw {} dt {}", columns, with, Quote(st.color),
                        Number(st.width), st.dash);
    if (st.point_type) spec += fmt::format(" pt {} ps {}", st.point_type, Number(st.point_size));
  }
  spec += s.title.empty() || !titled ? " notitle" : " title " + Quote(s.title);
  return spec;
}

void AppendLabels(std::string& out, const Panel& panel, double font_scale) {
  int tag = 1;
  for (const Label& l : panel.labels) {
    out += fmt::format("set label {} {} at {}{}, {}{} {} rotate by {} font {} tc rgb {} front\n",
                       tag++, Quote(l.text), l.graph_coordinates ? "graph " : "", Number(l.x),
                       l.graph_coordinates ? "graph " : "", Number(l.y), l.align,
                       Number(l.rotate_deg), FontSpec(font_scale * l.font_scale),
                       Quote(l.color.empty() ? "#000000" : l.color));
  }
}

// What a panel takes from its figure.
struct PanelContext {
  std::size_t figure = 0, index = 0;
  double font_scale = 1.0;
  bool fixed_margins = false;
  bool page_layout = false;  // multiplot margins/spacing set the panel sizes, and the
                             // page has one legend (AppendLegend)
};

void AppendPanel(std::string& out, const Panel& panel, const PanelContext& c) {
  const double font_scale = c.font_scale;
  AppendPanelReset(out, c.page_layout);
  out += fmt::format("set title {} font {}\n", Quote(panel.title), FontSpec(font_scale * 1.1));
  AppendAxis(out, "x", panel.x, font_scale);
  AppendAxis(out, "y", panel.y, font_scale);
  // Bottom and left always; top and right where a secondary scale is drawn.
  out += fmt::format("set border {} lw 1\n",
                     3 + (panel.x.secondary ? 4 : 0) + (panel.y.secondary ? 8 : 0));
  if (panel.zero_line)
    out += fmt::format("set xzeroaxis lt 1 lc rgb {} lw 1.5 dt 1\n", Quote("#707070"));
  if (c.fixed_margins && !c.page_layout) out += "set lmargin 12; set rmargin 4\n";
  if (c.page_layout || panel.key == "off") {
    out += "unset key\n";
  } else {
    out +=
        fmt::format("set key {} reverse Left opaque box lc rgb {} samplen 3 spacing 1.1 font {}\n",
                    panel.key, Quote("#b0b0b0"), FontSpec(font_scale * 0.95));
    // gnuplot's automatic margin leaves no room for a key under the x label.
    if (panel.key.find("bmargin") != std::string::npos) out += "set bmargin 5.5\n";
  }
  AppendLabels(out, panel, font_scale);
  std::vector<std::string> specs;
  bool has_data = false;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const Series& series = panel.series[s];
    if (series.key_only) {
      if (!c.page_layout) specs.push_back(SeriesSpec("keyentry", series));
    } else if (!series.x.empty()) {
      // With a page legend, that legend names each series once.
      specs.push_back(SeriesSpec(BlockName(c.figure, c.index, s), series, !c.page_layout));
      has_data = true;
    }
  }
  if (!has_data) {
    // gnuplot refuses an empty plot; draw the frame with a note instead.
    out += "set label 99 \"no data\" at graph 0.5, graph 0.5 center\n";
    if (!panel.x.range) out += "set xrange [0:1]\n";
    if (!panel.y.range) out += "set yrange [0:1]\n";
    out += "plot NaN notitle\n";
    return;
  }
  out += "plot ";
  for (std::size_t i = 0; i < specs.size(); ++i) out += (i ? ", \\\n     " : "") + specs[i];
  out += '\n';
}

// Panel sizes fixed on the page, in screen fractions: room (in pixels, scaled with the font)
// for tic and axis labels, panel titles, the figure title and, when no cell is free for
// it, a legend row at the bottom.
struct PageGeometry {
  double left, right, bottom, top, x_spacing, y_spacing;
};

bool LegendInFreeCell(const Figure& fig) {
  return static_cast<int>(fig.panels.size()) < fig.rows * fig.cols;
}

PageGeometry Geometry(const Figure& fig) {
  const double w = fig.width_px, h = fig.height_px, f = fig.font_scale;
  const double bottom_px = (70 + (LegendInFreeCell(fig) ? 0 : 40)) * f;
  const double top_px = (fig.title.empty() ? 35 : 70) * f;
  return {95 * f / w, 1 - 30 * f / w, bottom_px / h, 1 - top_px / h, 105 * f / w, 115 * f / h};
}

std::string PageLayout(const Figure& fig) {
  const PageGeometry g = Geometry(fig);
  return fmt::format(" margins {},{},{},{} spacing {},{}", Number(g.left), Number(g.right),
                     Number(g.bottom), Number(g.top), Number(g.x_spacing), Number(g.y_spacing));
}

// The page's legend: one more plot, frameless and empty, in the first free cell of the
// layout or else across the bottom of the page (a key inside a panel would wrap to that
// panel's width and hide data).
void AppendLegend(std::string& out, const Figure& fig) {
  double x0 = 0.02, x1 = 0.98, y0 = 0, y1 = 40.0 * fig.font_scale / fig.height_px;
  std::string layout = "horizontal";
  if (LegendInFreeCell(fig)) {
    const PageGeometry g = Geometry(fig);
    const double cell_w = (g.right - g.left - (fig.cols - 1) * g.x_spacing) / fig.cols;
    const double cell_h = (g.top - g.bottom - (fig.rows - 1) * g.y_spacing) / fig.rows;
    const int cell = static_cast<int>(fig.panels.size());
    const int row = cell / fig.cols, col = cell % fig.cols;
    x0 = g.left + col * (cell_w + g.x_spacing);
    x1 = x0 + cell_w;
    y1 = g.top - row * (cell_h + g.y_spacing);
    y0 = y1 - cell_h;
    layout = "vertical";
  }
  out += fmt::format(
      "set origin 0,0; set size 1,1\n"
      "set lmargin at screen {}; set rmargin at screen {}; set bmargin at screen {}; set "
      "tmargin at screen {}\n"
      "unset border; unset tics; unset mxtics; unset mytics; unset xlabel; unset ylabel; unset "
      "title; unset grid; unset label; unset xzeroaxis\n"
      "set xrange [0:1]; set yrange [0:1]\n"
      "set key center center {} reverse Left noopaque nobox samplen 3 spacing 1.3 width 1 "
      "font {}\n",
      Number(x0), Number(x1), Number(y0), Number(y1), layout, FontSpec(fig.font_scale));
  out += "plot NaN notitle";
  for (const Series& entry : fig.legend) out += ", " + SeriesSpec("keyentry", entry);
  out += '\n';
}

void AppendFigureBody(std::string& out, const Figure& fig, std::size_t figure) {
  const bool page_layout = !fig.legend.empty();
  const bool multi = fig.panels.size() > 1 || !fig.title.empty() || page_layout;
  if (multi) {
    out += fmt::format("set multiplot layout {},{} rowsfirst", fig.rows, fig.cols);
    if (page_layout) out += PageLayout(fig);
    if (!fig.title.empty()) {
      out += fmt::format(" title {} font {}", Quote(fig.title), FontSpec(fig.font_scale * 1.25));
    }
    out += '\n';
  }
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    AppendPanel(out, fig.panels[p], {figure, p, fig.font_scale, fig.fixed_margins, page_layout});
  }
  if (page_layout) AppendLegend(out, fig);
  if (multi) out += "unset multiplot\n";
}

}  // namespace

std::string EscapeEnhanced(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string GnuplotScript(const std::vector<FigureTarget>& targets) {
  std::string out = "# Written by vtolsim (src/plot); data inline as datablocks.\n";
  out += "set encoding utf8\n";
  for (std::size_t f = 0; f < targets.size(); ++f) {
    const Figure& fig = *targets[f].figure;
    if (fig.rows * fig.cols < static_cast<int>(fig.panels.size())) {
      throw std::logic_error("figure " + fig.stem + " has more panels than its layout holds");
    }
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
      for (std::size_t s = 0; s < fig.panels[p].series.size(); ++s) {
        if (fig.panels[p].series[s].key_only) continue;
        AppendDatablock(out, BlockName(f, p, s), fig.panels[p].series[s]);
      }
    }
  }
  for (std::size_t f = 0; f < targets.size(); ++f) {
    const FigureTarget& t = targets[f];
    const Figure& fig = *t.figure;
    const std::string font = FontSpec(fig.font_scale);
    out += fmt::format("\n# {}\nreset\nset encoding utf8\n", fig.stem);
    out += fmt::format(
        "set terminal pngcairo size {},{} enhanced font {} linewidth 1 background \"#ffffff\"\n",
        fig.width_px, fig.height_px, font);
    out += "set output " + Quote(t.png.string()) + "\n";
    AppendFigureBody(out, fig, f);
    out += "unset output\n";
    out += fmt::format(
        "set terminal svg size {},{} enhanced font {} linewidth 1 background \"#ffffff\"\n",
        fig.width_px, fig.height_px, font);
    out += "set output " + Quote(t.svg.string()) + "\n";
    AppendFigureBody(out, fig, f);
    out += "unset output\n";
  }
  return out;
}

}  // namespace vtol::plot
