// A scene: one run's definition, as read from a TOML file in scenes/. Every field has a
// default; io/scene_file.cpp validates each on load.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aero/near_trim.h"
#include "guidance/nominal_trajectory.h"
#include "guidance/synthesis.h"
#include "plant/plant.h"
#include "sim/gusts.h"
#include "sim/navigation.h"
#include "sim/turbulence_field.h"
#include "sim/vehicle_keys.h"
#include "sim/wind.h"

namespace vtol::sim {

struct TerminalErrors {
  double dh_m = 0;     // h - h_n at the stop range (positive: too high)
  double dvx_mps = 0;  // V_x - V_xn
  double dvz_mps = 0;  // V_z - V_zn (positive: descending too fast)
};

// The most steps a run may take (max_time_s / dt_s): each is a log row of about 170 bytes
// held in memory, so this bounds a run at under 1 GB; scene files beyond it are refused.
inline constexpr double kMaxLogRows = 4e6;

struct SceneDef {
  std::string name = "unnamed";
  std::string description;
  int report_run = 0;  // TR-64 Table 4 run number, 0 if the scene is not one of them

  // The aircraft (vehicles/*.toml) and the numbers the scene sets over its file.
  VehicleSettings vehicle;

  // Offsets from the nominal start, the schedule's first point (x = -3500 m, 250 m,
  // 25 m/s, level); the helicopter starts with the trim controls of the offset velocity
  // (eqs. 33-35), in equilibrium at the reference mass.
  struct Initial {
    double altitude_offset_m = 0;
    double vx_offset_mps = 0;
    double vz_offset_mps = 0;  // positive: descending faster
    double mass_factor = 1;    // initial mass / the vehicle's operating mass
  } initial;

  // The air: the steady wind (TR-64's, and a profile), discrete gusts and continuous
  // turbulence on top of it.
  WindModel wind;
  std::vector<DiscreteGust> gusts;
  TurbulenceDef turbulence;

  // What the guidance and the FCS see of the motion (perfect unless set).
  NavigationDef navigation;

  struct Aero {
    aero::TrimVelocity trim_velocity = aero::TrimVelocity::kInertial;
    aero::TrimForceMass trim_force_mass = aero::TrimForceMass::kReference;
  } aero;

  struct Guidance {
    enum class Schedule { kTable3, kSynthesized } schedule = Schedule::kTable3;
    // Overrides of Table 2's weights for the synthesized schedule (eqs. 9-11).
    std::optional<double> dz_f_m, dz_0_m, dvxc_0_mps, dvzc_0_mps;
    // The time-indexed synthesis of the terminal phases (flown when stop = touchdown).
    guidance::AxisWeights terminal_x{2.0, 0.5, 0.0};
    guidance::AxisWeights terminal_z{1.0, 0.5, 0.0};
  } guidance;

  guidance::NominalParams nominal;  // Figure 5's path (synthesized schedule, terminal phases)
  // [nominal] glide_path_deg: the glide as a flight-path angle, in place of glide_vz_mps
  // (which the reader then sets to cruise_vx_mps tan(angle)).
  std::optional<double> glide_path_deg;

  struct Sim {
    enum class Stop { kStartFlare, kTouchdown } stop = Stop::kStartFlare;
    plant::PlantModel model = plant::PlantModel::kRigid;
    double lag_time_constant_s = 1.0;  // tau of the point-mass-lag model
    double dt_s = 0.01;
    double stop_x_m = -600;   // start-flare range: terminal errors are taken here
    double max_time_s = 600;  // a run that has not stopped by then fails
  } sim;

  std::optional<TerminalErrors> expect;  // the report's Table 4 values, if any
};

}  // namespace vtol::sim
