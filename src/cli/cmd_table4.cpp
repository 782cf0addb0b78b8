// vtolsim table4: every run of TR-64 Table 4, ours beside the report's.
#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/fixed_text.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "plot/gnuplot_process.h"
#include "plot/table4_plots.h"
#include "sim/batch.h"

namespace vtol::cli {
namespace {

struct Table4Options {
  std::string json_path;
  std::string scenes_dir;
  std::string plots_dir;
  JobsOption jobs;
  SceneOverrides overrides;
  DataOption data;
  OutputOptions output;
};

// dh, dVx, dVz in the table's columns: signed, 2 places, no "-0.00" (cli/fixed_text.h).
std::string ErrorColumns(double dh_m, double dvx_mps, double dvz_mps) {
  return fmt::format("{:>8} {:>7} {:>7}", FixedText(dh_m, 2, true), FixedText(dvx_mps, 2, true),
                     FixedText(dvz_mps, 2, true));
}

std::string ErrorsText(const sim::RunResult& r) {
  if (!r.passed_stop_x) return "(" + std::string(sim::ToString(r.status)) + ")";
  const auto& e = r.terminal.errors;
  return ErrorColumns(e.dh_m, e.dvx_mps, e.dvz_mps);
}

std::string DifferenceText(const sim::RunResult& r, const sim::TerminalErrors& ref) {
  if (!r.passed_stop_x) return "";
  const auto& e = r.terminal.errors;
  return ErrorColumns(e.dh_m - ref.dh_m, e.dvx_mps - ref.dvx_mps, e.dvz_mps - ref.dvz_mps);
}

std::string LimitsText(const sim::LimitTimes& t) {
  std::string text;
  auto note = [&](const char* what, double s) {
    if (s > 0) text += fmt::format("{}{} {:.1f}", text.empty() ? "" : ", ", what, s);
  };
  note("dc=min", t.collective_min_s);
  note("dc=max", t.collective_max_s);
  note("de=min", t.longitudinal_min_s);
  note("de=max", t.longitudinal_max_s);
  note("Vxc=min", t.vxc_min_s);
  note("Vxc=max", t.vxc_max_s);
  note("Vzc=min", t.vzc_min_s);
  note("Vzc=max", t.vzc_max_s);
  return text.empty() ? "-" : text;
}

// The report beside the rigid body; with a second model, that model beside the rigid body.
void PrintTable(const std::vector<sim::SceneDef>& scenes, const std::vector<sim::RunResult>& rigid,
                const std::vector<sim::RunResult>* other, const std::string& other_name) {
  fmt::print("TR-64 Table 4: terminal errors at start-flare (x = {} m), trim velocity '{}'\n",
             scenes.front().sim.stop_x_m, io::ToString(scenes.front().aero.trim_velocity));
  fmt::print(
      "dh [m], dVx [m/s], dVz [m/s]; limits: seconds each control held a stop and each "
      "command its limit\n\n");
  const std::string second = other ? other_name : "ours - report";
  fmt::print("{:>3}  {:<20} | {:>25} | {:>25} | {:>25} | {}\n", "run", "scene", "report",
             "ours (rigid, table3)", second, "limits held [s]");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const sim::SceneDef& s = scenes[i];
    const sim::TerminalErrors& rep = *s.expect;
    fmt::print("{:>3}  {:<20} | {} | {:>25} | {:>25} | {}\n", s.report_run, s.name.substr(0, 20),
               ErrorColumns(rep.dh_m, rep.dvx_mps, rep.dvz_mps), ErrorsText(rigid[i]),
               other ? ErrorsText((*other)[i]) : DifferenceText(rigid[i], rep),
               LimitsText(rigid[i].limits));
  }
}

void PrintTouchdowns(const std::vector<sim::SceneDef>& scenes,
                     const std::vector<sim::RunResult>& results, const std::string& name) {
  fmt::print("\nTouchdown ({}): at first contact, and the gear until at rest\n\n", name);
  fmt::print("{:>3}  {:<20} | {:>8} {:>8} {:>8} {:>8} | {:>10} {:>8} {:>8} | {}\n", "run", "scene",
             "x [m]", "Vz [m/s]", "Vx [m/s]", "theta", "peak load", "depth", "bounce", "outcome");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const auto& r = results[i];
    if (!r.touchdown) {
      fmt::print("{:>3}  {:<20} | ({}: no touchdown)\n", scenes[i].report_run,
                 scenes[i].name.substr(0, 20), sim::ToString(r.status));
      continue;
    }
    const auto& t = *r.touchdown;
    fmt::print(
        "{:>3}  {:<20} | {:8.2f} {:8.3f} {:8.3f} {:7.2f}° | {:8.1f}kN {:6.1f}cm {:6.1f}cm | {}\n",
        scenes[i].report_run, scenes[i].name.substr(0, 20), t.x_m, t.vz_mps, t.vx_mps, t.theta_deg,
        t.peak_gear_load_N / 1000, t.max_penetration_m * 100, t.max_bounce_m * 100,
        sim::ToString(t.outcome));
  }
}

nlohmann::json OursJson(const sim::RunResult& r) {
  if (!r.passed_stop_x) return nullptr;
  const auto& e = r.terminal.errors;
  return {{"dh_m", e.dh_m}, {"dvx_mps", e.dvx_mps}, {"dvz_mps", e.dvz_mps}};
}

nlohmann::json MakeJson(const std::vector<sim::SceneDef>& scenes,
                        const std::vector<sim::RunResult>& results,
                        const std::vector<sim::RunResult>* other, const std::string& other_name) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const nlohmann::json summary = io::MakeSummary(scenes[i], results[i]);
    nlohmann::json run = {{"run", scenes[i].report_run},
                          {"scene", scenes[i].name},
                          {"status", summary["status"]},
                          {"report", summary["report"]},
                          {"ours", OursJson(results[i])},
                          {"limits", summary["limits"]},
                          {"outside_table_s", summary["outside_table_s"]}};
    if (other) run["models"] = {{other_name, OursJson((*other)[i])}};
    runs.push_back(run);
  }
  return {{"trim_velocity", io::ToString(scenes.front().aero.trim_velocity)}, {"runs", runs}};
}

int Table4(const Table4Options& o) {
  const std::filesystem::path data = o.data.Resolve();
  std::vector<sim::SceneDef> scenes = io::LoadReportScenesWith(
      o.scenes_dir.empty() ? data / "scenes" : std::filesystem::path(o.scenes_dir),
      o.overrides.Settings());
  const sim::SimModel model = io::LoadDefaultModel(data);
  // Every output is checked before flying. Without --json, the JSON goes with the plots.
  std::optional<base::OutputSet> plots;
  if (!o.plots_dir.empty()) {
    plot::CheckGnuplot({});
    plots.emplace(o.plots_dir, "table4 --plots", base::Placement::kOwnDirectory, o.output.policy());
  }
  const std::filesystem::path json_path = o.json_path.empty() && plots
                                              ? plots->dir() / "table4.json"
                                              : std::filesystem::path(o.json_path);
  std::optional<FileTarget> json;
  if (!json_path.empty()) json.emplace(json_path, plots ? &*plots : nullptr, o.output.policy());
  // The rigid body on Table 3's schedule always flies; --model and --schedule add their
  // variant beside it.
  const std::vector<sim::SceneDef> variant = scenes;
  for (auto& s : scenes) {
    s.sim.model = plant::PlantModel::kRigid;
    s.guidance.schedule = sim::SceneDef::Guidance::Schedule::kTable3;
  }
  const std::vector<sim::RunResult> results = sim::RunScenes(model, scenes, o.jobs.count);
  std::string other_name;
  if (variant.front().sim.model != plant::PlantModel::kRigid) {
    other_name = io::ToString(variant.front().sim.model);
  }
  if (variant.front().guidance.schedule == sim::SceneDef::Guidance::Schedule::kSynthesized) {
    other_name += other_name.empty() ? "synthesized" : ", synthesized";
  }
  std::vector<sim::RunResult> other;
  if (!other_name.empty()) other = sim::RunScenes(model, variant, o.jobs.count);
  const auto* other_ptr = other.empty() ? nullptr : &other;
  PrintTable(scenes, results, other_ptr, other_name);
  if (scenes.front().sim.stop == sim::SceneDef::Sim::Stop::kTouchdown) {
    PrintTouchdowns(scenes, results, "rigid, table3");
    if (other_ptr) PrintTouchdowns(scenes, *other_ptr, other_name);
  }
  if (json) {
    base::WriteWholeFile(json->path(),
                         MakeJson(scenes, results, other_ptr, other_name).dump(2) + "\n");
  }
  if (plots) {
    std::map<std::string, plot::RunLog> logs;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      logs.emplace(scenes[i].name, plot::RunLog::FromRows(results[i].log));
    }
    const auto files = plot::WriteTable4Plots(plots->staging(), json->path(), logs, model.schedule);
    if (json) json->Check();  // both outputs checked before either is put in place
    plots->Commit();
    fmt::print(
        "\nwrote {} plot files into {} (table4_errors, table4_altitude, table4_vx, table4_vz, "
        "fig09a ... fig23c)\n",
        files.size(), o.plots_dir);
  }
  if (json) {
    json->Commit();
    fmt::print("{}wrote {}\n", plots ? "" : "\n", json_path.string());
  }
  std::vector<sim::RunStatus> statuses;
  for (const std::vector<sim::RunResult>* runs : {&results, &std::as_const(other)}) {
    for (const auto& r : *runs) statuses.push_back(r.status);
  }
  return ExitCodeOf(statuses);
}

}  // namespace

void AddTable4Command(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<Table4Options>();
  CLI::App* cmd = app.add_subcommand(
      "table4", "Fly every run of TR-64 Table 4 and print the report's terminal errors and ours");
  cmd->add_option("--json", opts->json_path, "Also write the comparison as JSON to FILE");
  cmd->add_option("--scenes", opts->scenes_dir, "Scenes directory (default: <data>/scenes)");
  opts->jobs.AddTo(cmd);
  cmd->add_option("--plots", opts->plots_dir,
                  "Also draw into DIR (needs gnuplot): a bar chart of the terminal errors beside "
                  "the report's (table4_errors), a contact sheet of every run per quantity "
                  "(table4_altitude, table4_vx, table4_vz), and each run's figures under the "
                  "report's numbers and captions, fig09a ... fig23c (Table 4: run 10 is Figure "
                  "9 ... run 26 Figure 23; Figure 11's panels in the report's order, 11a "
                  "V_z, 11b V_x, 11c altitude)");
  opts->overrides.AddTo(cmd);
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Table4(*opts); }); });
}

}  // namespace vtol::cli
