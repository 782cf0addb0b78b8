// The interface every plant model implements, so that the same guidance flies the ODE
// rigid body and the point-mass models of eqs. (1)-(3). A plant holds no state of its own
// (at most a workspace): it advances a PlantState it is handed.
#pragma once

#include <stdexcept>

#include "aero/body_axes.h"
#include "plant/kinematics.h"
#include "plant/plant_state.h"

namespace vtol::plant {

enum class PlantModel {
  kRigid,         // the ODE rigid body with the near-trim aero and the FCS
  kPointMass,     // eqs. (1)-(3): the velocity is the command (a perfect autopilot)
  kPointMassLag,  // the command reached through a first-order lag
};

// What a step hands the plant; each model reads the part it needs.
struct PlantInput {
  aero::BodyVector force_body_N;  // rigid body: aerodynamic force on body axes
  double moment_Nm = 0;           // rigid body: pitching moment, nose-up positive
  double vxc_mps = 0;             // point masses: commanded velocity (V_z descending)
  double vzc_mps = 0;
  double theta_rad = 0;  // point masses: the attitude they are shown at (trim theta_o)
};

// The physics engine refused a step or an input (an ODE error or failed assertion).
class PhysicsEngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The kinematics of a plant state (x, z, V_x, V_z, theta, q in the report's frame).
Kinematics KinematicsOf(PlantModel model, const PlantState& s);

class Plant {
 public:
  virtual ~Plant() = default;
  // The state at `start`, with its ground contact (none yet touching).
  virtual PlantState Start(const Kinematics& start) const = 0;
  // Advances `s` by one step of dt_s for a body of mass_kg (the mass enters only the
  // rigid body's F = m a and gravity; eq. 26 changes it between steps).
  virtual void Step(const PlantInput& in, double mass_kg, double dt_s, PlantState& s) = 0;
};

}  // namespace vtol::plant
