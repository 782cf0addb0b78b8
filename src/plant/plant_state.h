// Everything of the plant that evolves, as plain values: the part of sim::SimState a
// snapshot restores. The ODE world is only a workspace the rigid body's values are copied
// into before each step and out of after it (plant/rigid_body.h).
#pragma once

#include <array>

#include "plant/kinematics.h"

namespace vtol::plant {

// The rigid body as ODE holds it, in ODE's world frame (X downrange, Y up, pitch about +Z),
// raw: the quaternion is the one handed to dBodySetQuaternion, before ODE normalises it,
// so that a restored run copies in exactly what the uninterrupted one did.
struct RigidBodyState {
  std::array<double, 3> position_m{};
  std::array<double, 4> quaternion{1, 0, 0, 0};  // (w, x, y, z)
  std::array<double, 3> linear_velocity_mps{};
  std::array<double, 3> angular_velocity_radps{};
};

// The runway under the plant after the last step: whether it bears on it, and how hard.
struct GroundContact {
  bool touching = false;
  double load_N = 0;         // total normal force of the runway on the gear
  double penetration_m = 0;  // deepest tyre bottom below the runway (0 if none)
  double clearance_m = 0;    // lowest tyre bottom above the runway (0 when touching)
};

struct PlantState {
  RigidBodyState body;  // the rigid body (PlantModel::kRigid)
  Kinematics point;     // the point masses of eqs. (1)-(3): their kinematics directly
  GroundContact ground;
};

// Out-of-plane drift of the rigid body; zero for a point mass (its body stays at rest).
inline PlaneResidual Residual(const PlantState& s) {
  return {s.body.position_m[2], s.body.linear_velocity_mps[2], s.body.angular_velocity_radps[0],
          s.body.angular_velocity_radps[1]};
}

}  // namespace vtol::plant
