// The continuous part of a flight in the air as one pure function of its state: the time
// derivative of the rigid body's kinematics and of the FCS integrators, from the same stages
// Step flies on (EvaluateSignals: sense, guidance, FCS, aerodynamics) and the equations of
// motion ODE integrates (plant::RigidBodyRates). The linearization (src/analysis/) takes its
// Jacobians of this, so that it linearizes what the simulation flies.
#pragma once

#include <optional>

#include "fcs/control_law.h"
#include "guidance/guidance_law.h"
#include "plant/kinematics.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "sim/simulation.h"

namespace vtol::sim {

// Controls the airframe flies instead of the FCS's: a loop broken at its actuator. The FCS
// still computes its own (StepSignals::controls), which is then what the loop would feed.
struct ControlOverride {
  std::optional<double> de_cm;
  std::optional<double> dc_cm;
};

struct FlightRates {
  plant::Kinematics kin;  // d/dt of each field: V_x, V_z, dV_x/dt, dV_z/dt, q, dq/dt
  fcs::FcsState fcs;      // d/dt of each integrator, eqs. (27)-(29)
  StepSignals signals;    // at the state, with the loads of the controls flown
};

// At the rigid body's kinematics `kin` with the rest of `state` (its FCS integrators, mass,
// time, guidance law). The mass is held: its rate, the fuel flow of eq. (26), changes the
// accelerations by a part in 10^5 per second and is left out.
FlightRates ComputeFlightRates(const SimModel& model, const SceneDef& scene,
                               const guidance::GuidanceModel& guidance,
                               const plant::Kinematics& kin, const SimState& state,
                               const ControlOverride& override_controls = {});

}  // namespace vtol::sim
