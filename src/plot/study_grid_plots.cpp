#include "plot/study_grid_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "plot/gnuplot_script.h"

namespace vtol::plot {
namespace {

// What a point of the figure is the mean of: "mean over 20 runs and wind.wz_mps".
std::string PointNote(const StudyFiles& study) {
  std::vector<std::string> over;
  if (study.runs) over.push_back(fmt::format("{} runs", *study.runs));
  for (std::size_t k = 2; k < study.grid_keys.size(); ++k) {
    over.push_back(EscapeEnhanced(study.grid_keys[k]));
  }
  if (over.empty()) return "a case per grid point";
  std::string note = "mean over " + over.front();
  for (std::size_t i = 1; i < over.size(); ++i) {
    note += (i + 1 == over.size() ? " and " : ", ") + over[i];
  }
  return note;
}

struct Mean {
  double sum = 0;
  std::size_t n = 0;
};

// The output's mean over the cases at each (second key, first key) value; a study with one
// grid key has one line, at second key 0.
std::map<double, std::map<double, Mean>> MeansByKeys(const StudyFiles& study,
                                                     const std::vector<double>& values) {
  const std::vector<double>& first = study.cases_csv.Numbers(study.grid_keys[0]);
  const std::vector<double>* second =
      study.grid_keys.size() > 1 ? &study.cases_csv.Numbers(study.grid_keys[1]) : nullptr;
  std::map<double, std::map<double, Mean>> means;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double at_second = second ? (*second)[i] : 0.0;
    if (!std::isfinite(first[i]) || !std::isfinite(at_second)) continue;  // not a grid point
    Mean& m = means[at_second][first[i]];
    if (!std::isfinite(values[i])) continue;  // the case has no such output
    m.sum += values[i];
    ++m.n;
  }
  return means;
}

// The grid key's values with a margin, so the end points stand clear of the frame; a key of
// one value gets a tenth of it either side.
Range PaddedRange(const std::vector<double>& values) {
  double largest = 0;
  for (const double v : values) {
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  }
  return FitRange({Series{"", values, values, {}}}, 0.04, std::max(0.2 * largest, 1e-6));
}

Style LineStyle(std::size_t index) {
  Style s = CategoryStyle(index);
  s.point_type = 7;
  s.point_size = 0.8;
  return s;
}

}  // namespace

std::optional<Figure> GridFigure(const StudyFiles& study, const std::vector<StudyOutput>& outputs,
                                 const std::string& stem) {
  if (study.grid_keys.empty()) return std::nullopt;
  const int rows = static_cast<int>(outputs.size());
  Figure fig = Page(stem, StudyTitle(study), 960, 80 + 400 * rows, rows, 1);
  fig.fixed_margins = true;
  const bool lines_per_value = study.grid_keys.size() > 1;
  bool any = false;  // a case with one of the outputs: without, there is nothing to draw
  for (const StudyOutput& output : outputs) {
    Panel p;
    p.title = fmt::format("{} {}: {}", output.name, output.symbol, PointNote(study));
    p.x.label = KeyAxisLabel(study.grid_keys[0]);
    p.y.label = AxisLabel(output);
    p.key = "off";
    p.zero_line = true;
    std::size_t line = 0;
    for (const auto& [value, by_first] :
         MeansByKeys(study, study.cases_csv.Numbers(output.column))) {
      Series s{lines_per_value ? KeyValueLabel(study.grid_keys[1], value) : "",
               {},
               {},
               LineStyle(line++)};
      for (const auto& [x, mean] : by_first) {
        s.x.push_back(x);
        s.y.push_back(mean.n > 0 ? mean.sum / static_cast<double>(mean.n) : std::nan(""));
        any = any || mean.n > 0;
      }
      p.series.push_back(std::move(s));
    }
    p.y.range = FitRange(p.series, 0.08, 1e-3);
    p.x.range = PaddedRange(study.cases_csv.Numbers(study.grid_keys[0]));
    fig.panels.push_back(std::move(p));
  }
  if (!any) return std::nullopt;
  if (lines_per_value) {
    for (const Series& s : fig.panels.front().series) {
      fig.legend.push_back({s.title, {}, {}, s.style, true});
    }
  }
  return fig;
}

}  // namespace vtol::plot
