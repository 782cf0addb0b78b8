// A whole run of a scene, from the trim start to the stop range: the time series and the
// figures its summary reports.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/log_schema.h"
#include "guidance/guidance_law.h"
#include "guidance/schedule.h"
#include "sim/envelope.h"
#include "sim/flying_qualities.h"
#include "sim/landing.h"
#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::sim {

// One logged instant: the state and what the stages computed from it, a field per column
// of log.csv, named as the column and in its order (base/log_schema.h says what each is).
struct LogRow {
#define VTOL_LOG_ROW_FIELD(name) double name;
  VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_ROW_FIELD)
#undef VTOL_LOG_ROW_FIELD
  const char* phase = "";  // the nominal's phase being flown (NominalPhase::name, a
                           // literal), or kOnGroundPhase from the first runway contact
};

inline constexpr const char* kOnGroundPhase = base::kOnGroundPhase;

// Seconds each control spent on each travel limit, and each guidance command on its limit.
struct LimitTimes {
  double collective_min_s = 0, collective_max_s = 0;
  double longitudinal_min_s = 0, longitudinal_max_s = 0;
  double vxc_min_s = 0, vxc_max_s = 0, vzc_min_s = 0, vzc_max_s = 0;
};

// How a run ended. A start-flare run that reached stop_x_m and a touchdown run judged
// `landed` succeeded; the rest did not (cli: exit codes 1 and 3).
enum class RunStatus {
  kReachedStop,  // start-flare: x reached stop_x_m
  kLanded,       // touchdown runs: judged from the contact to rest (sim/landing.h)
  kHardLanding,
  kCrashed,
  kDiverged,  // the health check's faults (sim/health.h)
  kGroundImpact,
  kLeftEnvelope,
  kTimeout,  // max_time_s passed first
};
bool Succeeded(RunStatus status);
bool IsLandingOutcome(RunStatus status);  // landed, hard-landing or crashed

struct TerminalState {
  double t_s = 0, x_m = 0, h_m = 0, vx_mps = 0, vz_mps = 0;
  TerminalErrors errors;  // against the schedule's nominal at x_m, signs as in Table 4
};

// The landing, for runs flown to touchdown: the state the first runway contact began from, and
// what the gear went through until the helicopter came to rest.
struct TouchdownReport {
  double t_s = 0, x_m = 0, vz_mps = 0, vx_mps = 0, theta_deg = 0;
  double peak_gear_load_N = 0;   // 0 for the point-mass models, which have no gear
  double max_penetration_m = 0;  // deepest tyre below the runway
  double max_bounce_m = 0;       // highest tyre clearance after the first contact
  double rest_t_s = 0;           // when it came to rest (the run's end)
  LandingOutcome outcome = LandingOutcome::kLanded;  // judged at the run's end
  std::string outcome_reason;                        // the limits exceeded
};

class Simulation;

// A guidance law of the caller's: the velocity command to fly from the simulation's current
// state, or none for the built-in guidance's (Simulation::SetCommand).
using CommandLaw = std::function<std::optional<guidance::VelocityCommand>(const Simulation&)>;

// What a run keeps besides its figures. A study's cases keep no log, only the rows at its
// range stations: every step's row written to fresh memory costs a case a fifth of its time.
struct RunOptions {
  bool keep_log = true;              // RunResult::log: every step
  std::vector<double> stations_x_m;  // increasing; RunResult::at_stations
  CommandLaw command_law;            // none: the scene's guidance flies
};

// What a study's case keeps: no log, the rows at `stations_x_m`.
inline RunOptions WithoutLog(std::vector<double> stations_x_m = {}) {
  RunOptions options;
  options.keep_log = false;
  options.stations_x_m = std::move(stations_x_m);
  return options;
}

struct RunResult {
  RunStatus status = RunStatus::kReachedStop;
  std::string reason;       // why it ended so: the fault, or the landing limits exceeded
  std::vector<LogRow> log;  // every step (RunOptions::keep_log)
  // The state where x first reached each of RunOptions::stations_x_m, linear in x between
  // steps; as many as the run reached.
  std::vector<LogRow> at_stations;
  bool passed_stop_x = false;                // the run reached stop_x_m
  TerminalState terminal;                    // at stop_x_m; valid when passed_stop_x
  std::optional<TouchdownReport> touchdown;  // runs flown to touchdown that met the runway
  LimitTimes limits;
  double fuel_burned_kg = 0;
  EnvelopeReport envelope;              // where the look-up velocity left Tables B-II..B-IV
  FlyingQualities flying_qualities;     // per phase of the log
  std::vector<std::string> warnings;    // what the run's numbers should be read with
  guidance::GuidanceSchedule schedule;  // the approach schedule flown (Table 3 or synthesized)
  long steps = 0;
};

// Flies the scene until x reaches scene.sim.stop_x_m (the terminal values are interpolated
// to exactly that range) or, with stop = touchdown, until it has landed and come to rest;
// or until the state goes non-finite or scene.sim.max_time_s passes.
RunResult RunScene(const SimModel& model, const SceneDef& scene, const RunOptions& options = {});

// The log row of the simulation's current state (what RunScene logs there).
LogRow LogRowOf(const Simulation& sim);

const char* ToString(RunStatus status);
// The status ToString names so; none for any other text (a study's "invalid", "error").
std::optional<RunStatus> RunStatusNamed(std::string_view name);

}  // namespace vtol::sim
