#include "io/run_outputs.h"

#include <fmt/compile.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "base/checked_file.h"
#include "base/log_schema.h"
#include "base/temporaries.h"
#include "base/units.h"
#include "io/scene_file.h"
#include "io/scene_writer.h"
#include "io/schedule_csv.h"

namespace vtol::io {
namespace {

namespace fs = std::filesystem;

nlohmann::json ErrorsJson(const sim::TerminalErrors& e) {
  return {{"dh_m", e.dh_m}, {"dvx_mps", e.dvx_mps}, {"dvz_mps", e.dvz_mps}};
}

nlohmann::json QualitiesJson(const sim::PhaseQualities& p) {
  const double g = units::kGravity_mps2;
  nlohmann::json j = {{"phase", p.phase},
                      {"t0_s", p.t0_s},
                      {"duration_s", p.duration_s},
                      {"theta_max_deg", p.theta_max_deg},
                      {"theta_min_deg", p.theta_min_deg},
                      {"theta_off_trim_max_deg", p.theta_off_trim_max_deg},
                      {"q_max_dps", p.q_max_dps},
                      {"ax_max_mps2", p.ax_max_mps2},
                      {"ax_max_g", p.ax_max_mps2 / g},
                      {"az_max_mps2", p.az_max_mps2},
                      {"az_max_g", p.az_max_mps2 / g},
                      {"jerk_max_mps3", p.jerk_max_mps3}};
  // On the runway the gear, not a trim, sets the attitude.
  if (p.phase == base::kOnGroundPhase) j["theta_off_trim_max_deg"] = nullptr;
  return j;
}

nlohmann::json FlyingQualitiesJson(const sim::FlyingQualities& fq) {
  nlohmann::json phases = nlohmann::json::array();
  for (const sim::PhaseQualities& p : fq.phases) phases.push_back(QualitiesJson(p));
  return {{"airborne", QualitiesJson(sim::AirborneQualities(fq))}, {"phases", phases}};
}

nlohmann::json EnvelopeJson(const sim::EnvelopeReport& e) {
  std::vector<const sim::Excursion*> worst;
  for (const auto& x : {&e.speed, &e.descent_rate}) {
    if (*x) worst.push_back(&**x);
  }
  if (worst.size() == 2 && worst[1]->By() > worst[0]->By()) std::swap(worst[0], worst[1]);
  nlohmann::json list = nlohmann::json::array();
  for (const sim::Excursion* x : worst) {
    list.push_back({{"quantity", x->quantity},
                    {"value_mps", x->value_mps},
                    {"limit_mps", x->limit_mps},
                    {"by_mps", x->By()},
                    {"t_s", x->t_s},
                    {"x_m", x->x_m},
                    {"phase", x->phase}});
  }
  return {{"seconds_outside", e.seconds_outside},
          {"seconds_beyond_tolerance", e.seconds_beyond_tolerance},
          {"tolerance_mps", base::kTableExcessTolerance_mps},
          {"worst", list}};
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
  j["outside_table_s"] = r.envelope.seconds_outside;  // as envelope.seconds_outside
  j["envelope"] = EnvelopeJson(r.envelope);
  j["flying_qualities"] = FlyingQualitiesJson(r.flying_qualities);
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
