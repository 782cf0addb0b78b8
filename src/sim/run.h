// A whole run of a scene, from the trim start to the stop range: the time series and the
// figures its summary reports.
#pragma once

#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::sim {

// One logged instant: the state and what the stages computed from it.
struct LogRow {
  double t_s, x_m, z_m, h_m, vx_mps, vz_mps, theta_deg, q_dps, de_cm, dc_cm, mass_kg;
  double vxc_mps, vzc_mps, zn_m, hn_m, vx_air_mps, vz_air_mps;
};

// Seconds each control spent on each travel limit.
struct LimitTimes {
  double collective_min_s = 0, collective_max_s = 0;
  double longitudinal_min_s = 0, longitudinal_max_s = 0;
};

enum class RunStatus { kReachedStop, kNonFinite, kTimeout };

struct TerminalState {
  double t_s = 0, x_m = 0, h_m = 0, vx_mps = 0, vz_mps = 0;
  TerminalErrors errors;  // against the schedule's nominal at x_m, signs as in Table 4
};

struct RunResult {
  RunStatus status = RunStatus::kReachedStop;
  std::string reason;       // why a run that did not reach the stop range ended
  std::vector<LogRow> log;  // every step, and the terminal instant last
  TerminalState terminal;   // valid when status == kReachedStop
  LimitTimes limits;
  double fuel_burned_kg = 0;
  double outside_table_s = 0;  // time the look-up velocity lay outside Tables B-II..B-IV
  long steps = 0;
};

// Flies the scene until x reaches scene.sim.stop_x_m (the terminal values are interpolated
// to exactly that range), the state goes non-finite, or scene.sim.max_time_s passes.
RunResult RunScene(const SimModel& model, const SceneDef& scene);

const char* ToString(RunStatus status);

}  // namespace vtol::sim
