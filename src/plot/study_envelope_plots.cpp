#include "plot/study_envelope_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/study_quantities.h"

namespace vtol::plot {
namespace {

constexpr const char* kOuterBandColor = "#cfe0f3";  // p0.1..p99.9
constexpr const char* kInnerBandColor = "#8fb6df";  // p5..p95

struct EnvelopeQuantity {
  const char* nominal_column;  // of envelope.csv
  const char* error_column;    // its prefix: "dh_m" -> dh_m.p50
  const char* name;
  const char* value_label;  // with units
  const char* error_label;
  double min_span;  // of the y axis, in its unit
};

const std::vector<EnvelopeQuantity>& Quantities() {
  static const std::vector<EnvelopeQuantity> q = {
      {"hn_m", "dh_m", "Altitude", "Altitude h [m]", "h - h_n [m]", 10.0},
      {"vxn_mps", "dvx_mps", "Downrange velocity", "V_x [m/s]", "V_x - V_{xn} [m/s]", 1.0},
      {"vzn_mps", "dvz_mps", "Vertical velocity", "V_z [m/s]  (+ descending)", "V_z - V_{zn} [m/s]",
       1.0}};
  return q;
}

// The stations every needed column has a value at (a station no case reached has none).
std::vector<std::size_t> DrawnStations(const base::ColumnTable& envelope,
                                       const EnvelopeQuantity& q) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < envelope.rows; ++r) {
    bool ok = std::isfinite(envelope.Numbers("x_m")[r]) &&
              std::isfinite(envelope.Numbers(q.nominal_column)[r]);
    for (const char* p : {"p0.1", "p5", "p50", "p95", "p99.9"}) {
      ok = ok && std::isfinite(envelope.Numbers(fmt::format("{}.{}", q.error_column, p))[r]);
    }
    if (ok) rows.push_back(r);
  }
  return rows;
}

Panel QuantityPanel(const base::ColumnTable& envelope, const EnvelopeQuantity& q,
                    EnvelopeAbout about, const std::vector<std::size_t>& rows) {
  const auto column = [&](const std::string& name) {
    std::vector<double> v;
    for (const std::size_t r : rows) {
      v.push_back(envelope.Numbers(name)[r] +
                  (about == EnvelopeAbout::kNominal ? envelope.Numbers(q.nominal_column)[r] : 0));
    }
    return v;
  };
  const auto percentile = [&](const char* p) {
    return column(fmt::format("{}.{}", q.error_column, p));
  };
  const std::vector<double> x = [&] {
    std::vector<double> v;
    for (const std::size_t r : rows) v.push_back(envelope.Numbers("x_m")[r]);
    return v;
  }();
  Panel p;
  const bool nominal = about == EnvelopeAbout::kNominal;
  p.title = nominal ? fmt::format("{}: the nominal, and the nominal plus the cases' errors", q.name)
                    : fmt::format("{}: the cases' error to the nominal", q.name);
  p.x.label = "Range x [m]";
  p.y.label = nominal ? q.value_label : q.error_label;
  p.key = "off";
  p.zero_line = !nominal;
  p.series.push_back(BandSeries("cases' p0.1 to p99.9", x, percentile("p0.1"), percentile("p99.9"),
                                kOuterBandColor));
  p.series.push_back(
      BandSeries("p5 to p95", x, percentile("p5"), percentile("p95"), kInnerBandColor));
  p.series.push_back({"median (p50)", x, percentile("p50"), OursStyle()});
  if (nominal) {
    std::vector<double> n;
    for (const std::size_t r : rows) n.push_back(envelope.Numbers(q.nominal_column)[r]);
    p.series.push_back({"nominal", x, n, NominalStyle()});
  }
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  p.x.range = Range{*lo, *hi};
  p.y.range = FitRange(p.series, 0.06, nominal ? q.min_span : 1e-3);
  return p;
}

// Where the bands are known (linear between), and how many cases reached each station when
// not all did.
std::string StationNote(const base::ColumnTable& envelope, std::uint64_t cases) {
  const std::vector<double>& x = envelope.Numbers("x_m");
  std::string note =
      x.size() > 1 ? fmt::format("  (stations {:g} m apart", std::abs(x[1] - x[0])) : "  (";
  double fewest = std::numeric_limits<double>::infinity(), most = 0;
  for (const double n : envelope.Numbers("n")) {
    fewest = std::min(fewest, n);
    most = std::max(most, n);
  }
  if (fewest != most || most != static_cast<double>(cases)) {
    const std::string reached = fewest == most ? fmt::format("{:.0f}", most)
                                               : fmt::format("{:.0f} to {:.0f}", fewest, most);
    note +=
        fmt::format("{}{} of the {} cases reached each", x.size() > 1 ? "; " : "", reached, cases);
  }
  return note == "  (" ? "" : note + ")";
}

}  // namespace

std::optional<Figure> EnvelopeFigure(const StudyFiles& study, EnvelopeAbout about) {
  if (!study.envelope || study.envelope->rows == 0) return std::nullopt;
  const base::ColumnTable& envelope = *study.envelope;
  Figure fig = Page(about == EnvelopeAbout::kNominal ? "envelope" : "envelope_errors",
                    StudyTitle(study), 960, 1280, 3, 1);
  fig.fixed_margins = true;
  for (const EnvelopeQuantity& q : Quantities()) {
    const std::vector<std::size_t> rows = DrawnStations(envelope, q);
    if (rows.empty()) return std::nullopt;
    fig.panels.push_back(QuantityPanel(envelope, q, about, rows));
  }
  // Under the last panel, where there is room: it says what the x axis was sampled at.
  fig.panels.back().x.label += StationNote(envelope, study.cases);
  for (const Series& s : fig.panels.front().series) {
    Series entry = s;
    entry.key_only = true;
    entry.x.clear();
    entry.y.clear();
    entry.y_upper.clear();
    fig.legend.push_back(std::move(entry));
  }
  return fig;
}

}  // namespace vtol::plot
