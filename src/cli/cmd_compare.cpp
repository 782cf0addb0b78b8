// vtolsim compare SCENE.toml: the scene flown by every plant model, compared along range
// (the approach) and against time (the terminal phases).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/checked_file.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "plot/compare_plots.h"
#include "plot/gnuplot_process.h"
#include "sim/batch.h"
#include "sim/compare.h"
#include "sim/guidance_setup.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

constexpr plant::PlantModel kModels[] = {plant::PlantModel::kRigid, plant::PlantModel::kPointMass,
                                         plant::PlantModel::kPointMassLag};

struct CompareOptions {
  std::string scene_path;
  std::string out_dir;
  double step_m = 10;
  double step_s = 0.1;
  bool no_plots = false;
  SceneOverrides overrides;
  DataOption data;
  OutputOptions output;
};

// A model's name as a column-name part: "point-mass" -> "point_mass".
std::string ColumnName(plant::PlantModel m) {
  std::string n = io::ToString(m);
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

// One part of the comparison as CSV: the grid column, each model's state on it, and each
// point-mass model minus the rigid body. The range part leaves out x, its grid.
void WriteComparisonCsv(const fs::path& path, const char* grid_column, const sim::Comparison& c,
                        bool with_x) {
  std::ostringstream out;
  out << grid_column;
  auto header = [&](const char* prefix, const std::string& n) {
    if (with_x) out << fmt::format(",{0}x_{1}_m", prefix, n);
    out << fmt::format(",{0}h_{1}_m,{0}vx_{1}_mps,{0}vz_{1}_mps", prefix, n);
  };
  for (auto m : kModels) header("", ColumnName(m));
  for (std::size_t m = 1; m < std::size(kModels); ++m) header("d", ColumnName(kModels[m]));
  out << '\n';
  auto values = [&](double x, double h, double vx, double vz) {
    if (with_x) out << fmt::format(",{}", x);
    out << fmt::format(",{},{},{}", h, vx, vz);
  };
  for (std::size_t i = 0; i < c.grid.size(); ++i) {
    out << fmt::format("{}", c.grid[i]);
    for (const auto& s : c.state) values(s[i].x_m, s[i].h_m, s[i].vx_mps, s[i].vz_mps);
    const auto& ref = c.state[0][i];
    for (std::size_t m = 1; m < c.state.size(); ++m) {
      const auto& s = c.state[m][i];
      values(s.x_m - ref.x_m, s.h_m - ref.h_m, s.vx_mps - ref.vx_mps, s.vz_mps - ref.vz_mps);
    }
    out << '\n';
  }
  base::WriteWholeFile(path, out.str());
}

// The span a part's grid covers, for the summary; null when it has none.
nlohmann::json GridJson(const sim::Comparison& c, const char* unit, double step) {
  if (c.grid.empty()) return nullptr;
  return {{std::string("from_") + unit, c.grid.front()},
          {std::string("to_") + unit, c.grid.back()},
          {std::string("step_") + unit, step}};
}

nlohmann::json DifferenceJson(const sim::ComparedState& d, bool with_x) {
  nlohmann::json j = {{"h_m", d.h_m}, {"vx_mps", d.vx_mps}, {"vz_mps", d.vz_mps}};
  if (with_x) j["x_m"] = d.x_m;
  return j;
}

// The start-flare errors and the largest differences of the approach.
void PrintAlongRange(const sim::SceneDef& scene, const std::vector<sim::RunResult>& results,
                     const sim::Comparison& along_range,
                     const std::vector<sim::ComparedState>& worst) {
  fmt::print("At start-flare (x = {} m), and the largest differences along range",
             scene.sim.stop_x_m);
  if (!along_range.grid.empty()) {
    fmt::print(" (x = {:.1f} .. {:.2f} m, while x increases)", along_range.grid.front(),
               along_range.grid.back());
  }
  fmt::print(":\n{:<15} | {:>8} {:>8} {:>8} | {:>10} {:>10} {:>10}\n", "model", "dh [m]", "dVx",
             "dVz", "max |dh|", "max |dVx|", "max |dVz|");
  for (std::size_t m = 0; m < results.size(); ++m) {
    const auto& r = results[m];
    const auto& e = r.terminal.errors;
    if (!r.passed_stop_x || worst.empty()) {
      fmt::print("{:<15} | ({})\n", io::ToString(kModels[m]), sim::ToString(r.status));
      continue;
    }
    fmt::print("{:<15} | {:+8.3f} {:+8.3f} {:+8.3f} | {:10.3f} {:10.3f} {:10.3f}\n",
               io::ToString(kModels[m]), e.dh_m, e.dvx_mps, e.dvz_mps, worst[m].h_m,
               worst[m].vx_mps, worst[m].vz_mps);
  }
}

// The largest differences of the terminal phases, and each model's touchdown.
void PrintAgainstTime(const std::vector<sim::RunResult>& results, const sim::PlantComparison& c,
                      const std::vector<sim::ComparedState>& worst) {
  const sim::Comparison& against_time = c.against_time;
  fmt::print("\nThe terminal phases against time t' from the start of the nominal's hover");
  if (against_time.grid.empty()) {
    fmt::print(" (not compared: a model never hovered)");
  } else {
    fmt::print(" (t' = {:.2f} .. {:.2f} s)", against_time.grid.front(), against_time.grid.back());
  }
  fmt::print(
      ", and the touchdowns:\n{:<15} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8}  {}\n",
      "model", "max |dx|", "|dh|", "|dVx|", "|dVz|", "t [s]", "t' [s]", "x [m]", "V_z", "outcome");
  for (std::size_t m = 0; m < results.size(); ++m) {
    fmt::print("{:<15} | ", io::ToString(kModels[m]));
    if (worst.empty()) {
      fmt::print("{:>8} {:>8} {:>8} {:>8} | ", "-", "-", "-", "-");
    } else {
      const auto& d = worst[m];
      fmt::print("{:8.3f} {:8.3f} {:8.3f} {:8.3f} | ", d.x_m, d.h_m, d.vx_mps, d.vz_mps);
    }
    const auto& td = results[m].touchdown;
    if (!td) {
      fmt::print("(no touchdown: {})\n", sim::ToString(results[m].status));
      continue;
    }
    const auto& origin = c.splits[m].origin_t_s;
    fmt::print("{:8.2f} {:>8} {:+8.3f} {:8.3f}  {}\n", td->t_s,
               origin ? fmt::format("{:.2f}", td->t_s - *origin) : "-", td->x_m, td->vz_mps,
               sim::ToString(td->outcome));
  }
}

int Compare(const CompareOptions& o) {
  const sim::SceneDef base = io::LoadSceneWith(o.scene_path, o.overrides.Settings());
  const fs::path data_dir = o.data.Resolve();
  const sim::SimModel model = io::LoadSceneModel(data_dir, base);
  const guidance::GuidanceModel guidance = sim::BuildGuidance(model, base);
  // Everything is checked before flying: gnuplot and the output directory.
  if (!o.no_plots) plot::CheckGnuplot({});
  const fs::path out_dir = o.out_dir.empty() ? DefaultOutputDir("runs/compare-", base, o.scene_path)
                                             : fs::path(o.out_dir);
  base::OutputSet out(out_dir, "compare", base::Placement::kOwnDirectory, o.output.policy());
  for (auto m : kModels) {
    for (const std::string& file : io::RunFileNames())
      out.Stage(std::string(io::ToString(m)) + "/" + file);
  }
  std::vector<sim::SceneDef> scenes;
  for (auto m : kModels) {
    scenes.push_back(base);
    scenes.back().sim.model = m;
  }
  const std::vector<sim::RunResult> results = sim::RunScenes(model, scenes, 0);
  const io::Provenance provenance = io::MakeProvenance(model, data_dir, base);  // one for all
  std::vector<const std::vector<sim::LogRow>*> logs;
  for (const auto& r : results) logs.push_back(&r.log);
  const sim::PlantComparison c = sim::CompareLogs(logs, guidance.nominal, o.step_m, o.step_s);
  const bool timed = !c.against_time.grid.empty();
  const std::vector<sim::ComparedState> range_worst = sim::MaxDifferences(c.along_range);
  const std::vector<sim::ComparedState> time_worst = sim::MaxDifferences(c.against_time);

  nlohmann::json summary = {{"scene", base.name},
                            {"along_range", GridJson(c.along_range, "m", o.step_m)},
                            {"against_time", GridJson(c.against_time, "s", o.step_s)},
                            {"time_origin", "the first row of the nominal's hover"},
                            {"models", nlohmann::json::array()}};
  const fs::path& tmp = out.staging();
  for (std::size_t m = 0; m < results.size(); ++m) {
    io::WriteRunFiles(tmp / io::ToString(kModels[m]), model, scenes[m], results[m], 1, provenance);
    const nlohmann::json entry = io::MakeSummary(scenes[m], results[m]);
    const auto& origin = c.splits[m].origin_t_s;
    summary["models"].push_back(
        {{"model", io::ToString(kModels[m])},
         {"status", entry["status"]},
         {"terminal", entry["terminal"]},
         {"touchdown", entry.value("touchdown", nlohmann::json(nullptr))},
         {"time_origin_s", origin ? nlohmann::json(*origin) : nlohmann::json(nullptr)},
         {"max_difference_from_rigid",
          {{"along_range", DifferenceJson(range_worst[m], false)},
           {"against_time",
            timed ? DifferenceJson(time_worst[m], true) : nlohmann::json(nullptr)}}}});
  }
  WriteComparisonCsv(tmp / "compare.csv", "x_m", c.along_range, false);
  if (timed) WriteComparisonCsv(tmp / "compare_time.csv", "t_s", c.against_time, true);
  base::WriteWholeFile(tmp / "compare.json", summary.dump(2) + "\n");
  if (!o.no_plots) plot::WriteComparePlots(tmp, tmp, guidance.approach);
  out.Commit();

  fmt::print("{}: each plant model against the rigid body\n\n", base.name);
  PrintAlongRange(base, results, c.along_range, range_worst);
  if (base.sim.stop == sim::SceneDef::Sim::Stop::kTouchdown)
    PrintAgainstTime(results, c, time_worst);
  const std::string plots =
      timed ? "compare.png/.svg, compare_time.png/.svg, " : "compare.png/.svg, ";
  fmt::print("\nwrote {}/ (compare.csv, {}compare.json, {}and each model's run files)\n",
             out_dir.string(), timed ? "compare_time.csv, " : "", o.no_plots ? "" : plots);
  std::vector<sim::RunStatus> statuses;
  for (const auto& r : results) statuses.push_back(r.status);
  return ExitCodeOf(statuses);
}

}  // namespace

void AddCompareCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Fly one scene with every plant model (rigid, point-mass, point-mass-lag) and compare "
      "their trajectories: along range while x increases (the approach), then against time "
      "from the start of the nominal's hover (hover and descent to touchdown)");
  cmd->add_option("scene", opts->scene_path, "Scene file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option(
      "--out", opts->out_dir,
      "Output directory: new, empty, or written by vtolsim (default: runs/compare-<scene name>)");
  cmd->add_flag("--no-plots", opts->no_plots,
                "Skip DIR/compare and compare_time .png/.svg (they need gnuplot)");
  cmd->add_option("--step", opts->step_m, "Range spacing of compare.csv (the approach) [m]")
      ->check(CLI::Range(0.1, 500.0));
  cmd->add_option("--time-step", opts->step_s,
                  "Time spacing of compare_time.csv (the terminal phases of a touchdown run) [s]")
      ->check(CLI::Range(0.01, 10.0));
  opts->overrides.AddTo(cmd, /*with_model=*/false);
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Compare(*opts); }); });
}

}  // namespace vtol::cli
