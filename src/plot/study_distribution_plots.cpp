#include "plot/study_distribution_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "plot/run_log.h"

namespace vtol::plot {
namespace {

// Points enough to show any spread's shape; keeps a scatter's SVG near 2 MB however many
// cases the study has.
constexpr std::size_t kMaxPoints = 20000;

constexpr const char* kSigmaColor = "#d55e00";
constexpr const char* kCep50Color = "#f5b98d";
constexpr const char* kCep95Color = "#fbe3cf";

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> out;
  std::copy_if(values.begin(), values.end(), std::back_inserter(out),
               [](double v) { return std::isfinite(v); });
  return out;
}

struct Bins {
  double lo = 0, width = 1;
  std::vector<double> counts;
};

// About 2 n^(1/3) bins (the Rice rule) between the smallest and the largest value; one bin
// when they are all the same to 1e-6 of their size (1e-6 absolute below 1): a spread of
// rounding noise (a point mass's sink rate at touchdown, 0.3 m/s to 2e-10) would give
// bins no axis can tell apart (gnuplot refuses a range under 1e-8 as empty).
Bins BinValues(const std::vector<double>& values) {
  const auto [min, max] = std::minmax_element(values.begin(), values.end());
  Bins b;
  std::size_t k = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(2 * std::cbrt(static_cast<double>(values.size())))), 5,
      60);
  b.lo = *min;
  b.width = (*max - *min) / static_cast<double>(k);
  if (!(*max - *min > 1e-6 * std::max(1.0, std::abs(*min)))) {
    k = 1;
    b.width = std::max(0.02 * std::abs(*min), 1e-6);
    b.lo = *min - 0.5 * b.width;
  }
  b.counts.assign(k, 0);
  for (const double v : values) {
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor((v - b.lo) / b.width)));
    ++b.counts[std::min(bin, k - 1)];  // the largest value closes the last bin
  }
  return b;
}

// "280 of 300 cases (the others have none)", or "300 cases".
std::string CasesNote(std::size_t n, std::uint64_t cases) {
  return n == cases ? fmt::format("{} cases", n)
                    : fmt::format("{} of {} cases (the others have none)", n, cases);
}

Style Points(const std::string& color) {
  Style s;
  s.color = color;
  s.lines = false;
  s.point_type = 7;  // a filled circle
  s.point_size = 0.6;
  return s;
}

// The cases that have both values, and those of them drawn: all, or of a larger study as
// many as kMaxPoints evenly spaced in case order.
struct PointRows {
  std::vector<std::size_t> all, drawn;
};

PointRows RowsWithBoth(const std::vector<double>& a, const std::vector<double>& b) {
  PointRows rows;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) rows.all.push_back(i);
  }
  for (const std::size_t k : ThinnedRows(rows.all.size(), kMaxPoints)) {
    rows.drawn.push_back(rows.all[k]);
  }
  return rows;
}

// "; 20000 of them drawn, evenly spaced in case order", or nothing when all are.
std::string DrawnNote(const PointRows& rows) {
  return rows.drawn.size() == rows.all.size()
             ? ""
             : fmt::format("; {} of them drawn, evenly spaced in case order", rows.drawn.size());
}

// Pearson's r.
double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : std::nan("");
}

// The outcomes in the colours that say how they went, the same in every study.
Style OutcomeStyle(const std::string& outcome, std::size_t index) {
  static const std::map<std::string, std::string> colors = {
      {"landed", "#1f5fa8"}, {"hard-landing", "#e69f00"}, {"crashed", "#000000"}};
  const auto it = colors.find(outcome);
  return Points(it != colors.end() ? it->second : CategoryStyle(3 + index).color);
}

}  // namespace

std::optional<Figure> HistogramFigure(const StudyFiles& study, const StudyOutput& output) {
  const std::vector<double> values = Finite(study.cases_csv.Numbers(output.column));
  if (values.empty()) return std::nullopt;
  const Bins bins = BinValues(values);
  const OutputStats stats =
      study.stats.count(output.column) ? study.stats.at(output.column) : OutputStats{};
  const double scale = stats.sd && *stats.sd > 0 ? *stats.sd : bins.width;
  Figure fig = Page(std::string("hist_") + output.stem, StudyTitle(study), 960, 640);
  Panel p;
  // The numbers in the title and on the lines, so the legend's entries stay short enough
  // for one row under the plot.
  p.title = fmt::format("{} {}: {}; bins of {} {}", output.name, output.symbol,
                        CasesNote(values.size(), study.cases), MagnitudeAtScale(bins.width, scale),
                        output.unit);
  if (stats.sd)
    p.title += fmt::format("; σ = {} {}", MagnitudeAtScale(*stats.sd, scale), output.unit);
  p.x.label = AxisLabel(output);
  p.y.label = "Cases per bin";
  p.key = "bmargin center horizontal";
  Style bar_style = OursStyle();
  bar_style.bars = true;
  bar_style.bar_width = bins.width;
  Series bars{"cases per bin", {}, {}, bar_style};
  double top = 0;
  for (std::size_t i = 0; i < bins.counts.size(); ++i) {
    bars.x.push_back(bins.lo + (static_cast<double>(i) + 0.5) * bins.width);
    bars.y.push_back(bins.counts[i]);
    top = std::max(top, bins.counts[i]);
  }
  p.series.push_back(std::move(bars));
  // The lines reach above the tallest bar, their values above them: the ±3σ values written
  // inward of their lines, so that they stay inside the frame.
  const double line_top = 1.1 * top, label_y = 1.15 * top;
  const auto mark = [&](double x, const std::string& title, const std::string& name,
                        const char* align, const Style& style) {
    p.series.push_back(VerticalLine(title, x, 0, line_top, style));
    // Padded with a blank each side: a gap between a line and a value written beside it.
    p.labels.push_back(DataLabel(
        x, label_y, fmt::format(" {} {} {} ", name, SignedAtScale(x, scale), output.unit), align));
  };
  double lo = bins.lo, hi = bins.lo + bins.width * static_cast<double>(bins.counts.size());
  if (stats.mean) {
    Style mean_style = NominalStyle();
    mean_style.dash = 1;
    mean_style.width = 2;
    mark(*stats.mean, "mean", "mean", "center", mean_style);
  }
  if (stats.mean_minus_3sd && stats.mean_plus_3sd && stats.sd) {
    Style sigma_style;
    sigma_style.color = kSigmaColor;
    sigma_style.dash = 2;
    mark(*stats.mean_minus_3sd, "mean ± 3σ", "-3σ", "left", sigma_style);
    mark(*stats.mean_plus_3sd, "", "+3σ", "right", sigma_style);
    lo = std::min(lo, *stats.mean_minus_3sd);
    hi = std::max(hi, *stats.mean_plus_3sd);
  }
  const double pad = 0.05 * (hi - lo);
  p.x.range = Range{lo - pad, hi + pad};
  p.y.range = Range{0, 1.22 * top};
  fig.panels.push_back(std::move(p));
  return fig;
}

std::optional<Figure> TerminalScatterFigure(const StudyFiles& study) {
  const std::vector<double>& dh = study.cases_csv.Numbers("terminal.dh_m");
  const std::vector<double>& dvz = study.cases_csv.Numbers("terminal.dvz_mps");
  const PointRows rows = RowsWithBoth(dh, dvz);
  if (rows.all.empty()) return std::nullopt;
  std::vector<double> all_dh, all_dvz;
  for (const std::size_t i : rows.all) {
    all_dh.push_back(dh[i]);
    all_dvz.push_back(dvz[i]);
  }
  Series points{"", {}, {}, Points(OursStyle().color)};
  for (const std::size_t i : rows.drawn) {
    points.x.push_back(dvz[i]);
    points.y.push_back(dh[i]);
  }
  Figure fig = Page("scatter_dh_dvz", StudyTitle(study), 960, 720);
  Panel p;
  const StudyOutput& h = TerminalOutputs()[0];
  const StudyOutput& vz = TerminalOutputs()[2];
  p.title =
      fmt::format("{} {} against {} {}: a point per case", h.name, h.symbol, vz.name, vz.symbol);
  p.x.label = AxisLabel(vz);
  p.y.label = AxisLabel(h);
  p.key = "off";
  p.zero_line = true;
  const double r = Correlation(all_dvz, all_dh);
  p.labels.push_back(
      GraphLabel(0.03, 0.94,
                 fmt::format("{}{}; correlation r = {}", CasesNote(rows.all.size(), study.cases),
                             DrawnNote(rows), std::isfinite(r) ? SignedFixed(r, 3) : "undefined")));
  p.series.push_back(std::move(points));
  p.y.range = FitRange(p.series, 0.1, 1e-6);
  fig.panels.push_back(std::move(p));
  return fig;
}

std::optional<Figure> TouchdownPointsFigure(const StudyFiles& study) {
  const std::vector<double>& x = study.cases_csv.Numbers("touchdown.x_m");
  const std::vector<double>& vz = study.cases_csv.Numbers("touchdown.vz_mps");
  const std::vector<std::string>& outcome = study.cases_csv.Texts("touchdown.outcome");
  const PointRows rows = RowsWithBoth(x, vz);
  if (rows.all.empty()) return std::nullopt;
  const double aim = study.cep.aim_x_m;
  double reach = 0;                          // the farthest point from the aim
  std::map<std::string, std::size_t> count;  // by outcome, of every case
  for (const std::size_t i : rows.all) {
    reach = std::max(reach, std::abs(x[i] - aim));
    ++count[outcome[i]];
  }
  std::map<std::string, Series> by_outcome;  // sorted by name: the same order in every study
  for (const std::size_t i : rows.drawn) {
    Series& s = by_outcome[outcome[i]];
    s.x.push_back(x[i]);
    s.y.push_back(vz[i]);
  }
  std::vector<Series> points;
  for (auto& [name, s] : by_outcome) {
    s.title = fmt::format("{} ({})", name.empty() ? "no outcome" : name, count[name]);
    s.style = OutcomeStyle(name, points.size());
    points.push_back(std::move(s));
  }
  const Range y = FitRange(points, 0.12, 0.05);
  const double cep95 = study.cep.cep95_m.value_or(0), cep50 = study.cep.cep50_m.value_or(0);
  const double half = 1.15 * std::max({reach, cep95, 1e-3});
  const double scale = std::max({cep50, reach, 1e-3});
  Figure fig = Page("touchdown_points", StudyTitle(study), 1100, 720);
  Panel p;
  p.title = fmt::format(
      "Touchdown points on the runway, a point per case{}, over bands at the aim x = {:g} m ± "
      "CEP50 and ± CEP95:\nthe half-widths about the aim that hold 50 % and 95 % of the points "
      "(in this vertical-plane\nmodel a touchdown point has only an x; the aim is the "
      "nominal's spot)",
      DrawnNote(rows).empty()
          ? ""
          : fmt::format(" ({} of {} drawn)", rows.drawn.size(), rows.all.size()),
      aim);
  p.x.label = "Touchdown point along the runway x_{td} [m]";
  p.y.label = "Sink rate at touchdown V_{z,td} [m/s]";
  // Beside the plot: the bands span its height, and a key under it would take two rows.
  p.key = "outside right top vertical";
  const auto band = [&](double radius, const char* name, const char* color) {
    p.series.push_back(
        BandSeries(fmt::format("aim ± {} = ±{} m", name, MagnitudeAtScale(radius, scale)),
                   {aim - radius, aim + radius}, {y.min, y.min}, {y.max, y.max}, color));
  };
  if (study.cep.cep95_m) band(cep95, "CEP95", kCep95Color);
  if (study.cep.cep50_m) band(cep50, "CEP50", kCep50Color);
  p.series.push_back(VerticalLine("aim", aim, y.min, y.max, NominalStyle()));
  p.series.insert(p.series.end(), points.begin(), points.end());
  p.x.range = Range{aim - half, aim + half};
  p.y.range = y;
  fig.panels.push_back(std::move(p));
  return fig;
}

}  // namespace vtol::plot
