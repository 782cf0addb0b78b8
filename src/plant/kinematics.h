// The plant's state as the rest of the simulation sees it, in the report's frame
// (docs/ARCHITECTURE.md): x downrange, z positive down, V_z positive descending, theta nose-up.
#pragma once

namespace vtol::plant {

struct Kinematics {
  double x_m = 0;
  double z_m = 0;
  double vx_mps = 0;
  double vz_mps = 0;
  double theta_rad = 0;
  double q_radps = 0;  // pitch rate, nose-up positive
};

// Out-of-plane residuals of the physics engine's body, all zero for a body that stays in
// the vertical plane and rotates only in pitch.
struct PlaneResidual {
  double lateral_position_m = 0;
  double lateral_velocity_mps = 0;
  double roll_rate_radps = 0;
  double yaw_rate_radps = 0;
};

}  // namespace vtol::plant
