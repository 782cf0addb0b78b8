// vtolsim table4: every run of TR-64 Table 4, ours beside the report's.
#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/common.h"
#include "io/input_error.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "sim/batch.h"

namespace vtol::cli {
namespace {

struct Table4Options {
  std::string json_path;
  std::string scenes_dir;
  int jobs = 0;
  SceneOverrides overrides;
  DataOption data;
};

// The scenes of Table 4: every *.toml in the directory with a run number and expected
// values, ordered by run number.
std::vector<sim::SceneDef> LoadTable4Scenes(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, 0, "not a scenes directory");
  std::vector<sim::SceneDef> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    sim::SceneDef scene = io::LoadScene(entry.path());
    if (scene.report_run > 0 && scene.expect) scenes.push_back(std::move(scene));
  }
  if (scenes.empty()) throw InputError(dir, 0, "no scene with a 'run' number and [expect]");
  std::sort(scenes.begin(), scenes.end(),
            [](const auto& a, const auto& b) { return a.report_run < b.report_run; });
  return scenes;
}

void PrintTable(const std::vector<sim::SceneDef>& scenes,
                const std::vector<sim::RunResult>& results) {
  fmt::print("TR-64 Table 4: terminal errors at start-flare (x = {} m), trim velocity '{}'\n\n",
             scenes.front().sim.stop_x_m, io::ToString(scenes.front().aero.trim_velocity));
  fmt::print("{:>3}  {:<28} | {:>25} | {:>25} | {:>25} | {}\n", "run", "scene",
             "report  dh  dVx  dVz", "ours  dh  dVx  dVz", "ours - report", "limits held [s]");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const sim::SceneDef& s = scenes[i];
    const sim::RunResult& r = results[i];
    const sim::TerminalErrors& rep = *s.expect;
    std::string ours = "(" + std::string(sim::ToString(r.status)) + ")", diff;
    if (r.status == sim::RunStatus::kReachedStop) {
      const auto& e = r.terminal.errors;
      ours = fmt::format("{:+8.2f} {:+7.2f} {:+7.2f}", e.dh_m, e.dvx_mps, e.dvz_mps);
      diff = fmt::format("{:+8.2f} {:+7.2f} {:+7.2f}", e.dh_m - rep.dh_m, e.dvx_mps - rep.dvx_mps,
                         e.dvz_mps - rep.dvz_mps);
    }
    std::string limits;
    auto note = [&](const char* what, double t) {
      if (t > 0) limits += fmt::format("{}{} {:.1f}", limits.empty() ? "" : ", ", what, t);
    };
    note("dc=min", r.limits.collective_min_s);
    note("dc=max", r.limits.collective_max_s);
    note("de=min", r.limits.longitudinal_min_s);
    note("de=max", r.limits.longitudinal_max_s);
    fmt::print("{:>3}  {:<28} | {:+8.2f} {:+7.2f} {:+7.2f} | {:>25} | {:>25} | {}\n", s.report_run,
               s.name.substr(0, 28), rep.dh_m, rep.dvx_mps, rep.dvz_mps, ours, diff,
               limits.empty() ? "-" : limits);
  }
}

nlohmann::json MakeJson(const std::vector<sim::SceneDef>& scenes,
                        const std::vector<sim::RunResult>& results) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const nlohmann::json summary = io::MakeSummary(scenes[i], results[i]);
    nlohmann::json ours = nullptr;
    if (results[i].status == sim::RunStatus::kReachedStop) {
      ours = {{"dh_m", summary["terminal"]["dh_m"]},
              {"dvx_mps", summary["terminal"]["dvx_mps"]},
              {"dvz_mps", summary["terminal"]["dvz_mps"]}};
    }
    runs.push_back({{"run", scenes[i].report_run},
                    {"scene", scenes[i].name},
                    {"status", summary["status"]},
                    {"report", summary["report"]},
                    {"ours", ours},
                    {"limits", summary["limits"]},
                    {"outside_table_s", summary["outside_table_s"]}});
  }
  return {{"trim_velocity", io::ToString(scenes.front().aero.trim_velocity)}, {"runs", runs}};
}

int Table4(const Table4Options& o) {
  const std::filesystem::path data = o.data.Resolve();
  std::vector<sim::SceneDef> scenes = LoadTable4Scenes(
      o.scenes_dir.empty() ? data / "scenes" : std::filesystem::path(o.scenes_dir));
  for (auto& s : scenes) o.overrides.ApplyTo(s);
  const sim::SimModel model = sim::LoadModel(data);
  const std::vector<sim::RunResult> results = sim::RunScenes(model, scenes, o.jobs);
  PrintTable(scenes, results);
  if (!o.json_path.empty()) {
    io::WriteFileAtomically(o.json_path, MakeJson(scenes, results).dump(2) + "\n");
    fmt::print("\nwrote {}\n", o.json_path);
  }
  const bool all_ok = std::all_of(results.begin(), results.end(), [](const auto& r) {
    return r.status == sim::RunStatus::kReachedStop;
  });
  return all_ok ? kExitOk : kExitFailure;
}

}  // namespace

void AddTable4Command(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<Table4Options>();
  CLI::App* cmd = app.add_subcommand(
      "table4", "Fly every run of TR-64 Table 4 and print the report's terminal errors and ours");
  cmd->add_option("--json", opts->json_path, "Also write the comparison as JSON to FILE");
  cmd->add_option("--scenes", opts->scenes_dir, "Scenes directory (default: <data>/scenes)");
  cmd->add_option("--jobs,-j", opts->jobs, "Parallel runs (default: one per core)");
  opts->overrides.AddTo(cmd);
  opts->data.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Table4(*opts); }); });
}

}  // namespace vtol::cli
