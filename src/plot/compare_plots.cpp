#include "plot/compare_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "plot/gnuplot_script.h"
#include "plot/overlay_plots.h"
#include "plot/schedule_series.h"
#include "plot/write_figures.h"

namespace vtol::plot {
namespace {

// The models' column stems, in file order: "h_point_mass_m" -> "point_mass".
std::vector<std::string> ModelsOf(const RunLog& csv) {
  std::vector<std::string> models;
  for (const std::string& n : csv.names()) {
    if (n.size() > 4 && n.rfind("h_", 0) == 0 && n.compare(n.size() - 2, 2, "_m") == 0) {
      models.push_back(n.substr(2, n.size() - 4));
    }
  }
  return models;
}

std::string DisplayName(std::string model) {
  std::replace(model.begin(), model.end(), '_', '-');
  return model;
}

struct Quantity {
  const char* column;  // "h" -> h_<model>_m
  const char* unit_suffix;
  std::optional<Nominal> nominal;  // its stored nominal, drawn against range
  const char* name;
  const char* axis_label;
  const char* difference_label;
  double min_span;
};

const Quantity kRange{"x", "m", std::nullopt, "Range", "x [m]", "x - x_{rigid} [m]", 1.0};
const Quantity kAltitude{"h", "m", Nominal::kAltitude, "Altitude", "h [m]", "h - h_{rigid} [m]",
                         10.0};
const Quantity kVx{
    "vx", "mps", Nominal::kVx, "Downrange velocity", "V_x [m/s]", "V_x - V_{x,rigid} [m/s]", 1.0};
const Quantity kVz{"vz",
                   "mps",
                   Nominal::kVz,
                   "Vertical velocity",
                   "V_z [m/s]  (+ descending)",
                   "V_z - V_{z,rigid} [m/s]",
                   1.0};

// What a figure is drawn against: its CSV's first column.
struct Grid {
  const char* column;
  const char* label;
  const char* what;  // in the title: "along range"
};

constexpr Grid kRangeGrid{"x_m", "Range x [m]", "along range"};
constexpr Grid kTimeGrid{"t_s", "Time from the start of the nominal's hover t' [s]",
                         "against time in the terminal phases"};

Series ColumnSeries(const RunLog& csv, const Grid& grid, const std::string& column) {
  return {"", csv.Column(grid.column), csv.Column(column), {}};
}

// Each quantity's values for every model (left) and each model minus the first (right)
// against the grid, with the stored nominal when `schedule` is given (range grids only),
// drawn by the overlay's panels (overlay_plots.h): model m in OverlayStyle(m) in both.
Figure ComparisonFigure(const RunLog& csv, const std::string& stem, const std::string& scene,
                        const Grid& grid, const std::vector<Quantity>& quantities,
                        const guidance::GuidanceSchedule* schedule) {
  const std::vector<std::string> models = ModelsOf(csv);
  if (models.empty() || csv.rows() == 0) {
    throw InputError(stem + ".csv: no h_<model>_m column or no rows");
  }
  const std::vector<double>& at = csv.Column(grid.column);
  const auto [lo, hi] = std::minmax_element(at.begin(), at.end());
  const int rows = static_cast<int>(quantities.size());
  Figure fig = Page(stem,
                    fmt::format("{}: the plant models {} (left), and each minus {} (right)",
                                EscapeEnhanced(scene), grid.what, DisplayName(models.front())),
                    1400, 400 * rows, rows, 2);
  Axis x;
  x.label = grid.label;
  x.range = Range{*lo, *hi};
  std::optional<Series> legend_reference;
  for (const Quantity& q : quantities) {
    std::optional<Series> reference;
    if (schedule && q.nominal) {
      // The schedule ends at start-flare: no flat line past it in a touchdown run.
      reference = NominalSeries(*schedule, *q.nominal, *lo, std::min(*hi, schedule->last_x_m()),
                                "nominal (Table 3)");
      legend_reference = reference;
    }
    std::vector<Series> values, differences;
    for (std::size_t m = 0; m < models.size(); ++m) {
      values.push_back(
          ColumnSeries(csv, grid, fmt::format("{}_{}_{}", q.column, models[m], q.unit_suffix)));
      if (m > 0) {
        differences.push_back(
            ColumnSeries(csv, grid, fmt::format("d{}_{}_{}", q.column, models[m], q.unit_suffix)));
      }
    }
    fig.panels.push_back(
        OverlayPanel(q.name, x, q.axis_label, std::move(values), q.min_span, reference));
    Panel d = OverlayPanel(std::string(q.name) + ", minus " + DisplayName(models[0]), x,
                           q.difference_label, std::move(differences), 1e-3, std::nullopt, 1);
    d.zero_line = true;
    fig.panels.push_back(std::move(d));
  }
  std::vector<std::string> names;
  for (const std::string& m : models) names.push_back(DisplayName(m));
  fig.legend = OverlayLegend(names, legend_reference);
  return fig;
}

}  // namespace

std::vector<Figure> CompareFigures(const RunLog& csv, const std::string& scene,
                                   const guidance::GuidanceSchedule& schedule) {
  return {ComparisonFigure(csv, "compare", scene, kRangeGrid, {kAltitude, kVx, kVz}, &schedule)};
}

std::vector<Figure> CompareTimeFigures(const RunLog& compare_time_csv, const std::string& scene) {
  return {ComparisonFigure(compare_time_csv, "compare_time", scene, kTimeGrid,
                           {kRange, kAltitude, kVx, kVz}, nullptr)};
}

std::vector<std::filesystem::path> WriteComparePlots(const std::filesystem::path& dir,
                                                     const std::filesystem::path& out_dir,
                                                     const guidance::GuidanceSchedule& schedule,
                                                     const PlotOptions& options) {
  const RunLog csv = RunLog::ReadSeries(dir / "compare.csv");
  std::string scene = dir.filename().string();
  if (std::filesystem::exists(dir / "compare.json")) {
    const std::string text = base::ReadWholeFile(dir / "compare.json", "comparison summary");
    try {
      scene = nlohmann::json::parse(text).value("scene", scene);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(dir / "compare.json", 0, std::string("not valid JSON: ") + e.what());
    }
  }
  std::vector<Figure> figures = CompareFigures(csv, scene, schedule);
  if (std::filesystem::exists(dir / "compare_time.csv")) {
    const std::vector<Figure> timed =
        CompareTimeFigures(RunLog::ReadSeries(dir / "compare_time.csv"), scene);
    figures.insert(figures.end(), timed.begin(), timed.end());
  }
  return WriteFigures(out_dir, figures, options);
}

}  // namespace vtol::plot
