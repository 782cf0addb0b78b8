#include "sim/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fcs/weight_on_wheels.h"
#include "plant/fuel_burn.h"
#include "plant/point_mass.h"
#include "plant/rigid_body.h"
#include "sim/guidance_setup.h"

namespace vtol::sim {
namespace {

bool IsFinite(const plant::Kinematics& k) {
  return std::isfinite(k.x_m) && std::isfinite(k.z_m) && std::isfinite(k.vx_mps) &&
         std::isfinite(k.vz_mps) && std::isfinite(k.theta_rad) && std::isfinite(k.q_radps);
}

std::unique_ptr<plant::Plant> MakePlant(const SimModel& model, const SceneDef& scene) {
  switch (scene.sim.model) {
    case plant::PlantModel::kPointMass:
      return std::make_unique<plant::PointMassPlant>(0.0, model.gear);
    case plant::PlantModel::kPointMassLag:
      return std::make_unique<plant::PointMassPlant>(scene.sim.lag_time_constant_s, model.gear);
    case plant::PlantModel::kRigid:
      break;
  }
  // The gear exists only where the run means to land.
  std::optional<tables::GearData> gear;
  if (scene.sim.stop == SceneDef::Sim::Stop::kTouchdown) gear = model.gear;
  return std::make_unique<plant::RigidBodyPlant>(model.vehicle.mass_kg, model.vehicle.iyy_kgm2,
                                                 model.aero_constants.gravity_mps2, gear);
}

// The gusts and turbulence at an instant.
Wind GustAt(const SceneDef& scene, const SimState& state, double t_s, double x_m) {
  Wind w = GustsAt(scene.gusts, t_s, x_m);
  if (scene.turbulence.On()) {
    w.wx_mps += state.turbulence.gust.wx_mps;
    w.wz_mps += state.turbulence.gust.wz_mps;
  }
  return w;
}

// The initial state of a scene: trim flight (eqs. 33-35) at the nominal start offset by
// the scene's initial errors, in the air it meets there (the turbulence already developed).
SimState MakeInitialState(const SimModel& model, const SceneDef& scene,
                          const guidance::GuidanceModel& guidance, const plant::Plant& plant,
                          const GustFilters* gust_filters) {
  const guidance::GuidancePoint start = guidance.approach.At(guidance.approach.first_x_m());
  plant::Kinematics kin;
  kin.x_m = start.x_m;
  kin.z_m = start.zn_m - scene.initial.altitude_offset_m;
  kin.vx_mps = start.vxcn_mps + scene.initial.vx_offset_mps;
  kin.vz_mps = start.vzcn_mps + scene.initial.vz_offset_mps;
  SimState state;
  if (gust_filters) state.turbulence = StartTurbulence(scene.turbulence, *gust_filters, -kin.z_m);
  const Wind steady = WindAt(scene.wind, kin.x_m, -kin.z_m);
  const Wind gust = GustAt(scene, state, 0, kin.x_m);
  const tables::TrimPoint trim = model.trim
                                     .Lookup(kin.vx_mps - (steady.wx_mps + gust.wx_mps),
                                             kin.vz_mps - (steady.wz_mps + gust.wz_mps))
                                     .trim;
  kin.theta_rad = trim.theta_o_rad;
  kin.q_radps = 0;
  state.plant = plant.Start(kin);
  // The FCS is trimmed on the altitude it will fly on: the measured one.
  double sensed_z_m = kin.z_m;
  if (scene.navigation.On()) {
    state.navigation = StartNavigation(scene.navigation, kin, scene.sim.dt_s);
    sensed_z_m = Sensed(state.navigation, 0, kin).z_m;
  }
  state.fcs = fcs::TrimFcsState(model.gains, trim, sensed_z_m);
  state.mass_kg = model.vehicle.mass_kg * scene.initial.mass_factor;
  return state;
}

}  // namespace

StepSignals EvaluateSignals(const SimModel& model, const SceneDef& scene,
                            const guidance::GuidanceModel& guidance, const plant::Kinematics& kin,
                            const SimState& state,
                            const std::optional<guidance::VelocityCommand>& command) {
  StepSignals s;
  s.kin = kin;
  // Sense: what the navigation system measures; the wind at the aircraft (steady, gusts,
  // turbulence) and the air-relative velocity.
  s.sensed = kin;
  if (scene.navigation.On()) {
    s.sensed = Sensed(state.navigation, state.steps, kin);
    s.velocity_error_mps = {state.navigation.error[2], state.navigation.error[3]};
  }
  const Wind steady = WindAt(scene.wind, kin.x_m, -kin.z_m);
  s.gust = GustAt(scene, state, state.t_s, kin.x_m);
  if (state.touchdown) {
    // On the runway the near-trim tables know nothing of a rotor lowered to flat pitch:
    // the gusts act in proportion to the collective left above its stop, fading out as
    // the weight-on-wheels controls lower it (docs/MODEL.md).
    const double left = fcs::CollectiveLeft(model.limits, *state.touchdown, state.t_s);
    s.gust = {s.gust.wx_mps * left, s.gust.wz_mps * left};
  }
  s.wind = {steady.wx_mps + s.gust.wx_mps, steady.wz_mps + s.gust.wz_mps};
  s.v_air_mps = {kin.vx_mps - s.wind.wx_mps, kin.vz_mps - s.wind.wz_mps};
  // Guidance, eqs. (16)-(17): on the schedule at the (measured) range, or on the nominal at
  // the current time once the terminal law flies.
  s.guidance =
      guidance::EvaluateGuidance(guidance, state.guidance, state.t_s, s.sensed.x_m, s.sensed.z_m);
  if (command) s.guidance.command = *command;
  s.command = guidance::LimitCommand(s.guidance.command, model.command_limits);
  if (scene.sim.model != plant::PlantModel::kRigid) {
    s.loads.lookup = model.trim.Lookup(s.v_air_mps.x, s.v_air_mps.z);
    s.controls.de_cm = s.controls.de_unsaturated_cm = s.loads.lookup.trim.de_o_cm;
    s.controls.dc_cm = s.controls.dc_unsaturated_cm = s.loads.lookup.trim.dc_o_cm;
    return s;
  }
  // FCS, eqs. (30)-(32), saturated at the vehicle's travel limits.
  s.controls = fcs::EvaluateFcs(model.gains, model.limits, state.fcs,
                                {s.command.vxc_mps, s.command.vzc_mps, s.sensed.vx_mps,
                                 s.sensed.vz_mps, kin.theta_rad, kin.q_radps, s.sensed.z_m});
  if (state.touchdown) {
    s.controls = fcs::WeightOnWheelsControls(model.gains, model.limits, *state.touchdown, state.t_s,
                                             kin.theta_rad, kin.q_radps);
  }
  // Aerodynamics, eqs. (20)-(25).
  s.loads =
      AeroLoads(model, scene, kin, s.v_air_mps, s.controls.de_cm, s.controls.dc_cm, state.mass_kg);
  return s;
}

aero::NearTrimLoads AeroLoads(const SimModel& model, const SceneDef& scene,
                              const plant::Kinematics& kin, const aero::EarthVector& v_air_mps,
                              double de_cm, double dc_cm, double mass_kg) {
  const bool trim_on_air = scene.aero.trim_velocity == aero::TrimVelocity::kAir;
  const aero::EarthVector v_inertial{kin.vx_mps, kin.vz_mps};
  return aero::ComputeNearTrimLoads(
      model.trim, model.aero_constants,
      {v_air_mps, trim_on_air ? v_air_mps : v_inertial, kin.theta_rad, kin.q_radps, de_cm, dc_cm,
       scene.aero.trim_force_mass == aero::TrimForceMass::kCurrent
           ? mass_kg
           : model.aero_constants.reference_mass_kg});
}

Simulation::Simulation(const SimModel& model, const SceneDef& scene)
    : Simulation(WithVehicleSettings(model, scene.vehicle), scene, SettingsApplied{}) {
  state_ = MakeInitialState(model_, scene_, guidance_, *plant_,
                            gust_filters_ ? &*gust_filters_ : nullptr);
}

Simulation::Simulation(const SimModel& model, const SceneDef& scene, const SimState& state)
    : Simulation(WithVehicleSettings(model, scene.vehicle), scene, SettingsApplied{}) {
  state_ = state;
}

Simulation::Simulation(SimModel model, const SceneDef& scene, SettingsApplied)
    : model_(std::move(model)),
      scene_(scene),
      guidance_(BuildGuidance(model_, scene_)),
      plant_(MakePlant(model_, scene_)) {
  if (scene_.turbulence.On()) gust_filters_.emplace(scene_.turbulence.Form());
}

plant::Kinematics Simulation::kinematics() const {
  if (!kinematics_) kinematics_ = plant::KinematicsOf(scene_.sim.model, state_.plant);
  return *kinematics_;
}

const StepSignals& Simulation::signals() const {
  if (!signals_) {
    signals_ = EvaluateSignals(model_, scene_, guidance_, kinematics(), state_, command_);
  }
  return *signals_;
}

void Simulation::SetCommand(const std::optional<guidance::VelocityCommand>& command) {
  if (!command && !command_) return;  // the guidance's, as before: the signals stand
  command_ = command;
  signals_.reset();
}

bool Simulation::Step() {
  const bool advanced = Advance();
  // SetCommand's command was for this step alone, flown or refused: the next is the guidance's.
  if (command_) {
    command_.reset();
    signals_.reset();
  }
  return advanced;
}

bool Simulation::Advance() {
  const double dt = scene_.sim.dt_s;
  // Signals of the current state: sense, guidance, command limits, FCS, aerodynamics.
  const StepSignals& s = signals();
  // Health: the state and the loads about to be applied, checked before the engine sees them.
  fault_ = CheckHealth(
      {state_.t_s, s.kin, s.v_air_mps, s.loads.force_N, s.loads.moment_Nm, state_.mass_kg,
       model_.aero_constants.reference_mass_kg * model_.aero_constants.gravity_mps2,
       model_.vehicle.iyy_kgm2, scene_.sim.stop != SceneDef::Sim::Stop::kTouchdown, &model_.gear});
  if (fault_) return false;
  // Plant: the loads (rigid body) or the commands (point masses) of these signals,
  // integrated over one step. The point masses fly their commands exactly - in the velocity
  // the navigation system measures, as an ideal FCS would - so the truth is off by the
  // sensor's error (its delay, which no ideal loop could close, left out).
  try {
    plant_->Step({s.loads.force_N, s.loads.moment_Nm, s.command.vxc_mps - s.velocity_error_mps.x,
                  s.command.vzc_mps - s.velocity_error_mps.z, s.loads.lookup.trim.theta_o_rad},
                 state_.mass_kg, dt, state_.plant);
  } catch (const plant::PhysicsEngineError& e) {
    // ODE is not exception-safe: after this its world is only fit to be destroyed, and the
    // run ends here.
    fault_ = HealthFault{Fault::kDiverged, fmt::format("the physics engine failed at t = {:.2f} "
                                                       "s: {}",
                                                       state_.t_s, e.what())};
    return false;
  }
  // The laws' own states over the same step, from the rates at its start: the FCS
  // integrators of eqs. (27)-(29) and the fuel burn of eq. (26).
  state_.fcs = fcs::AdvanceFcs(state_.fcs, s.controls.rate, dt);
  const plant::FuelBurn fuel =
      plant::BurnFuel({state_.mass_kg, state_.fuel_burned_kg},
                      s.loads.lookup.trim.fuel_flow_kgps * model_.fuel_flow_factor, dt);
  state_.mass_kg = fuel.mass_kg;
  state_.fuel_burned_kg = fuel.fuel_burned_kg;
  ++state_.steps;
  state_.t_s = static_cast<double>(state_.steps) * dt;
  kinematics_.reset();
  const plant::Kinematics kin = kinematics();
  if (!IsFinite(kin)) {
    signals_.reset();
    fault_ = HealthFault{Fault::kDiverged,
                         fmt::format("the state became non-finite at t = {:.2f} s", state_.t_s)};
    return false;
  }
  // The air and the navigation system at the new state: the turbulence advanced over the
  // distance the step flew through the air, the drift over its time, and a measurement.
  if (gust_filters_) {
    // The speed relative to the steady air (the gusts left out, lest the filter feed on itself).
    const double speed_mps =
        std::hypot(s.v_air_mps.x + s.gust.wx_mps, s.v_air_mps.z + s.gust.wz_mps);
    state_.turbulence = AdvanceTurbulence(scene_.turbulence, *gust_filters_, state_.turbulence,
                                          state_.steps, -kin.z_m, speed_mps, dt);
  }
  double sensed_x_m = kin.x_m;
  if (scene_.navigation.On()) {
    AdvanceNavigation(scene_.navigation, state_.steps, kin, dt, state_.navigation);
    sensed_x_m = Sensed(state_.navigation, state_.steps, kin).x_m;
  }
  // Touchdown: the first runway contact records what the weight-on-wheels controls start
  // from; guidance: the terminal law takes over past the approach schedule (as measured).
  if (!state_.touchdown && state_.plant.ground.touching) {
    fcs::WeightOnWheels w;
    w.contact_t_s = state_.t_s;
    w.contact_theta_rad = kin.theta_rad;
    w.contact_de_cm = s.controls.de_cm;
    // Lowered from the collective then, but from no higher than the trim's: a collective
    // above trim at the contact (a gust's or a noisy sensor's moment) would hold the thrust
    // that lifts the helicopter off again while it comes down.
    w.contact_dc_cm = std::min(s.controls.dc_cm, s.loads.lookup.trim.dc_o_cm);
    state_.touchdown = w;
  }
  state_.guidance = guidance::AdvanceGuidance(guidance_, state_.guidance, state_.t_s, sensed_x_m);
  signals_.reset();  // they were the state's before the step: `s` is gone from here on
  return true;
}

}  // namespace vtol::sim
