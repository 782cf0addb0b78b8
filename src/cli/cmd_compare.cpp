// vtolsim compare SCENE.toml: the scene flown by every plant model, compared along range.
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

// compare.csv: each model's altitude and velocities on a common range grid, and each
// point-mass model minus the rigid body.
void WriteCompareCsv(const fs::path& path, const sim::RangeComparison& c) {
  std::ostringstream out;
  out << "x_m";
  for (auto m : kModels) {
    const std::string n = ColumnName(m);
    out << fmt::format(",h_{0}_m,vx_{0}_mps,vz_{0}_mps", n);
  }
  for (std::size_t m = 1; m < std::size(kModels); ++m) {
    const std::string n = ColumnName(kModels[m]);
    out << fmt::format(",dh_{0}_m,dvx_{0}_mps,dvz_{0}_mps", n);
  }
  out << '\n';
  for (std::size_t i = 0; i < c.x_m.size(); ++i) {
    out << c.x_m[i];
    for (const auto& s : c.state)
      out << fmt::format(",{},{},{}", s[i].h_m, s[i].vx_mps, s[i].vz_mps);
    const auto& ref = c.state[0][i];
    for (std::size_t m = 1; m < c.state.size(); ++m) {
      const auto& s = c.state[m][i];
      out << fmt::format(",{},{},{}", s.h_m - ref.h_m, s.vx_mps - ref.vx_mps,
                         s.vz_mps - ref.vz_mps);
    }
    out << '\n';
  }
  base::WriteWholeFile(path, out.str());
}

int Compare(const CompareOptions& o) {
  sim::SceneDef base = io::LoadScene(o.scene_path, o.overrides.settings);
  o.overrides.ApplyTo(base);
  const fs::path data_dir = o.data.Resolve();
  const sim::SimModel model = io::LoadSceneModel(data_dir, base);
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
  const sim::RangeComparison c = sim::CompareAlongRange(logs, o.step_m);
  const std::vector<sim::MaxDifference> worst = sim::MaxDifferences(c);

  nlohmann::json summary = {{"scene", base.name}, {"models", nlohmann::json::array()}};
  const fs::path& tmp = out.staging();
  for (std::size_t m = 0; m < results.size(); ++m) {
    io::WriteRunFiles(tmp / io::ToString(kModels[m]), model, scenes[m], results[m], 1, provenance);
    const nlohmann::json entry = io::MakeSummary(scenes[m], results[m]);
    summary["models"].push_back(
        {{"model", io::ToString(kModels[m])},
         {"status", entry["status"]},
         {"terminal", entry["terminal"]},
         {"max_difference_from_rigid",
          {{"h_m", worst[m].h_m}, {"vx_mps", worst[m].vx_mps}, {"vz_mps", worst[m].vz_mps}}}});
  }
  WriteCompareCsv(tmp / "compare.csv", c);
  base::WriteWholeFile(tmp / "compare.json", summary.dump(2) + "\n");
  if (!o.no_plots) plot::WriteComparePlots(tmp, tmp, sim::BuildGuidance(model, base).approach);
  out.Commit();

  fmt::print(
      "{}: terminal errors at x = {} m and the largest differences from the rigid body "
      "along range\n\n",
      base.name, base.sim.stop_x_m);
  fmt::print("{:<15} | {:>8} {:>8} {:>8} | {:>10} {:>10} {:>10}\n", "model", "dh [m]", "dVx", "dVz",
             "max |dh|", "max |dVx|", "max |dVz|");
  for (std::size_t m = 0; m < results.size(); ++m) {
    const auto& r = results[m];
    const auto& e = r.terminal.errors;
    if (!r.passed_stop_x) {
      fmt::print("{:<15} | ({})\n", io::ToString(kModels[m]), sim::ToString(r.status));
      continue;
    }
    fmt::print("{:<15} | {:+8.3f} {:+8.3f} {:+8.3f} | {:10.3f} {:10.3f} {:10.3f}\n",
               io::ToString(kModels[m]), e.dh_m, e.dvx_mps, e.dvz_mps, worst[m].h_m,
               worst[m].vx_mps, worst[m].vz_mps);
  }
  fmt::print("\nwrote {}/ (compare.csv, compare.json, {}and each model's run files)\n",
             out_dir.string(), o.no_plots ? "" : "compare.png, compare.svg, ");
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
      "their trajectories along range");
  cmd->add_option("scene", opts->scene_path, "Scene file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option(
      "--out", opts->out_dir,
      "Output directory: new, empty, or written by vtolsim (default: runs/compare-<scene name>)");
  cmd->add_flag("--no-plots", opts->no_plots, "Skip DIR/compare.png and .svg (they need gnuplot)");
  cmd->add_option("--step", opts->step_m, "Range spacing of compare.csv [m]")
      ->check(CLI::Range(0.1, 500.0));
  opts->overrides.AddTo(cmd, /*with_model=*/false);
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Compare(*opts); }); });
}

}  // namespace vtol::cli
