#include "io/run_outputs.h"

#include <fmt/compile.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>
#include <sstream>
#include <string>

#include "base/checked_file.h"
#include "base/log_schema.h"
#include "base/temporaries.h"
#include "io/scene_file.h"
#include "io/scene_writer.h"
#include "io/schedule_csv.h"

namespace vtol::io {
namespace {

namespace fs = std::filesystem;

nlohmann::json ErrorsJson(const sim::TerminalErrors& e) {
  return {{"dh_m", e.dh_m}, {"dvx_mps", e.dvx_mps}, {"dvz_mps", e.dvz_mps}};
}

}  // namespace

void WriteLogCsv(const fs::path& path, const std::vector<sim::LogRow>& log, int every) {
  // Formatted a block at a time into one buffer that stays in the cache, and written as it
  // fills: the text of a long run (3.9 MB for the nominal) is never held whole, and no
  // fresh memory is touched for it.
  constexpr std::size_t kBlockBytes = 1 << 16;
  base::CheckedFile file(path);
  fmt::memory_buffer text;
  text.reserve(2 * kBlockBytes);
  fmt::format_to(std::back_inserter(text), "{}\n", fmt::join(base::kLogColumns, ","));
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (i % static_cast<std::size_t>(every) != 0 && i + 1 != log.size()) continue;
    const sim::LogRow& r = log[i];
    // "{}" is the shortest text that reads back as the same double: the same run gives
    // the same bytes, and a reader gets back exactly what was logged.
#define VTOL_LOG_FIELD_FORMAT(name) "{},"
#define VTOL_LOG_FIELD_VALUE(name) r.name,
    fmt::format_to(std::back_inserter(text),
                   FMT_COMPILE(VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_FIELD_FORMAT) "{}\n"),
                   VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_FIELD_VALUE) r.phase);
#undef VTOL_LOG_FIELD_VALUE
#undef VTOL_LOG_FIELD_FORMAT
    if (text.size() >= kBlockBytes) {
      file.Write({text.data(), text.size()});
      text.clear();
    }
  }
  file.Write({text.data(), text.size()});
  file.Close();
}

nlohmann::json MakeSummary(const sim::SceneDef& scene, const sim::RunResult& r) {
  nlohmann::json j;
  j["scene"] = scene.name;
  j["description"] = scene.description;
  if (scene.report_run) j["report_run"] = scene.report_run;
  j["status"] = sim::ToString(r.status);
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["settings"] = {{"dt_s", scene.sim.dt_s},
                   {"model", ToString(scene.sim.model)},
                   {"schedule", ToString(scene.guidance.schedule)},
                   {"stop", ToString(scene.sim.stop)},
                   {"stop_x_m", scene.sim.stop_x_m},
                   {"trim_velocity", ToString(scene.aero.trim_velocity)},
                   {"trim_force_mass", ToString(scene.aero.trim_force_mass)}};
  if (r.passed_stop_x) {
    nlohmann::json t = ErrorsJson(r.terminal.errors);
    t["x_m"] = r.terminal.x_m;
    t["t_s"] = r.terminal.t_s;
    t["h_m"] = r.terminal.h_m;
    t["vx_mps"] = r.terminal.vx_mps;
    t["vz_mps"] = r.terminal.vz_mps;
    j["terminal"] = t;
  } else {
    j["terminal"] = nullptr;
  }
  if (r.touchdown) {
    const sim::TouchdownReport& td = *r.touchdown;
    j["touchdown"] = {{"t_s", td.t_s},
                      {"x_m", td.x_m},
                      {"vz_mps", td.vz_mps},
                      {"vx_mps", td.vx_mps},
                      {"theta_deg", td.theta_deg},
                      {"peak_gear_load_N", td.peak_gear_load_N},
                      {"max_penetration_m", td.max_penetration_m},
                      {"max_bounce_m", td.max_bounce_m},
                      {"rest_t_s", td.rest_t_s},
                      {"outcome", sim::ToString(td.outcome)},
                      {"outcome_reason", td.outcome_reason}};
  } else if (scene.sim.stop == sim::SceneDef::Sim::Stop::kTouchdown) {
    j["touchdown"] = nullptr;
  }
  j["report"] = scene.expect ? ErrorsJson(*scene.expect) : nlohmann::json(nullptr);
  j["limits"] = {{"collective_min_s", r.limits.collective_min_s},
                 {"collective_max_s", r.limits.collective_max_s},
                 {"longitudinal_min_s", r.limits.longitudinal_min_s},
                 {"longitudinal_max_s", r.limits.longitudinal_max_s},
                 {"vxc_min_s", r.limits.vxc_min_s},
                 {"vxc_max_s", r.limits.vxc_max_s},
                 {"vzc_min_s", r.limits.vzc_min_s},
                 {"vzc_max_s", r.limits.vzc_max_s}};
  j["fuel_burned_kg"] = r.fuel_burned_kg;
  j["outside_table_s"] = r.outside_table_s;
  j["steps"] = r.steps;
  j["warnings"] = r.warnings;
  return j;
}

const std::vector<std::string>& RunFileNames() {
  static const std::vector<std::string> names = {"log.csv", "summary.json", "scene.toml",
                                                 "schedule.csv"};
  return names;
}

void WriteRunFiles(const fs::path& dir, const sim::SimModel& model, const sim::SceneDef& scene,
                   const sim::RunResult& result, int log_every, const Provenance& provenance) {
  base::MakeDirectories(dir);
  WriteLogCsv(dir / "log.csv", result.log, log_every);
  nlohmann::json summary = MakeSummary(scene, result);
  summary["provenance"] = ToJson(provenance);
  base::WriteWholeFile(dir / "summary.json", summary.dump(2) + "\n");
  base::WriteWholeFile(dir / "scene.toml", FormatResolvedScene(scene, model));
  std::ostringstream schedule;
  WriteScheduleCsv(schedule, result.schedule);
  base::WriteWholeFile(dir / "schedule.csv", schedule.str());
}

}  // namespace vtol::io
