// One simulated approach: the constant model, the evolving state, and the fixed step.
// Step() reads top to bottom: signals (sense, guidance, FCS, aero), health, plant, the
// laws' own states, touchdown and guidance phase.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "aero/near_trim.h"
#include "fcs/control_law.h"
#include "fcs/weight_on_wheels.h"
#include "guidance/guidance_law.h"
#include "plant/kinematics.h"
#include "plant/plant.h"
#include "sim/health.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "sim/turbulence_field.h"
#include "sim/vehicle_keys.h"
#include "sim/wind.h"

namespace vtol::sim {

// Everything that changes during a run, and nothing else (MuJoCo's mjData): a copy of it
// and the model and scene it was flown with resume the run exactly (Simulation below).
struct SimState {
  long steps = 0;  // steps taken; t_s = steps * dt, free of summation drift
  double t_s = 0;
  // The rigid body as ODE holds it (or the point mass's kinematics), and the runway
  // contact of the last step. The kinematics are derived from it: plant::KinematicsOf.
  plant::PlantState plant;
  fcs::FcsState fcs;                 // integrators of eqs. (27)-(29)
  guidance::GuidanceState guidance;  // which guidance law is flying
  // Set at the first runway contact: from then on the weight-on-wheels controls fly.
  std::optional<fcs::WeightOnWheels> touchdown;
  double mass_kg = 0;          // eq. (26)
  double fuel_burned_kg = 0;   // integral of the fuel flow
  TurbulenceState turbulence;  // the gust filters (scene.turbulence on)
  NavigationState navigation;  // drift and recent measurements (scene.navigation on)
};

// Everything one step computes from the state before integrating; the log records it.
struct StepSignals {
  plant::Kinematics kin;
  plant::Kinematics sensed;  // what the navigation system tells the laws (= kin if perfect)
  // The velocity sensor's error now, before its delay: the point masses, whose FCS is
  // perfect, fly the command in measured velocity, off from the truth by this.
  aero::EarthVector velocity_error_mps{0, 0};
  Wind wind;                          // all of it, at the aircraft
  Wind gust;                          // the part of `wind` that is gusts and turbulence
  aero::EarthVector v_air_mps;        // inertial minus wind
  guidance::GuidanceOutput guidance;  // the commands and the nominal they steer to
  guidance::VelocityCommand command;
  fcs::FcsOutput controls;
  aero::NearTrimLoads loads;
};

// The stages of a step before the plant, as one pure function of model, scene and state
// (kin: the state's kinematics, or any others to evaluate the laws at).
// For the point-mass models the FCS and the aero forces do not exist: the controls are
// reported at their trim values for the current velocity, and the look-up still gives the
// fuel flow and the attitude the point is shown at.
// `command`, when set, is flown in place of the guidance's (within the same command limits):
// a guidance law of the caller's against the same plant and FCS.
StepSignals EvaluateSignals(const SimModel& model, const SceneDef& scene,
                            const guidance::GuidanceModel& guidance, const plant::Kinematics& kin,
                            const SimState& state,
                            const std::optional<guidance::VelocityCommand>& command = {});

// The aerodynamics stage of EvaluateSignals, eqs. (20)-(25): the loads at `kin` in the air
// v_air_mps with the controls (de, dc) on a body of mass_kg (the scene's aero options).
aero::NearTrimLoads AeroLoads(const SimModel& model, const SceneDef& scene,
                              const plant::Kinematics& kin, const aero::EarthVector& v_air_mps,
                              double de_cm, double dc_cm, double mass_kg);

class Simulation {
 public:
  // The start of the scene: trim flight (eqs. 33-35) at the nominal start offset by the
  // scene's initial errors.
  Simulation(const SimModel& model, const SceneDef& scene);
  // Resumes a run from its state() (taken with the same model and scene): it continues
  // bit for bit as the run it was taken from.
  Simulation(const SimModel& model, const SceneDef& scene, const SimState& state);

  // Advances one fixed step scene.sim.dt_s. Returns false, with fault() set, when the health
  // check (sim/health.h) fails before the step (nothing advanced), when the physics engine
  // fails, or when the step ends in a non-finite state.
  bool Step();
  // The velocity command to fly from the current state in place of the guidance's, for the
  // next Step only (none: the guidance's again). It passes the vehicle's command limits as the
  // guidance's does, and signals() and the log show it.
  void SetCommand(const std::optional<guidance::VelocityCommand>& command);

  const SimModel& model() const { return model_; }  // with the scene's vehicle settings
  const SceneDef& scene() const { return scene_; }
  const SimState& state() const { return state_; }
  plant::Kinematics kinematics() const;  // of the state (plant::KinematicsOf)
  // The signals at the current state (what the next Step flies on), computed once per state.
  const StepSignals& signals() const;
  const guidance::GuidanceModel& guidance() const { return guidance_; }
  const std::optional<HealthFault>& fault() const { return fault_; }

 private:
  bool Advance();             // Step's work, whatever becomes of SetCommand's command
  struct SettingsApplied {};  // the scene's vehicle settings are already over `model`
  Simulation(SimModel model, const SceneDef& scene, SettingsApplied);

  SimModel model_;  // the model with the scene's vehicle settings (WithVehicleSettings)
  SceneDef scene_;
  guidance::GuidanceModel guidance_;     // constant per run, built from model and scene
  std::unique_ptr<plant::Plant> plant_;  // a workspace only: the state is state_.plant
  SimState state_;
  std::optional<GustFilters> gust_filters_;  // scene.turbulence on
  // Derived from state_ when first asked for (each state's kinematics once: for a rigid
  // body they take a quaternion normalisation and an atan2).
  mutable std::optional<plant::Kinematics> kinematics_;
  mutable std::optional<StepSignals> signals_;
  std::optional<HealthFault> fault_;
  std::optional<guidance::VelocityCommand> command_;  // SetCommand's, until the next Step
};

}  // namespace vtol::sim
