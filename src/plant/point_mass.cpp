#include "plant/point_mass.h"

#include <algorithm>
#include <cmath>

namespace vtol::plant {

PointMassPlant::PointMassPlant(const Kinematics& start, double lag_s)
    : state_(start), lag_s_(lag_s) {}

void PointMassPlant::Step(const PlantInput& in, double dt_s) {
  if (lag_s_ > 0) {
    // The exact solution of the lag over a step with the command held: no step-size limit.
    const double keep = std::exp(-dt_s / lag_s_);
    const double vx0 = state_.vx_mps, vz0 = state_.vz_mps;
    state_.vx_mps = in.vxc_mps + (vx0 - in.vxc_mps) * keep;
    state_.vz_mps = in.vzc_mps + (vz0 - in.vzc_mps) * keep;
    // Position: the integral of that velocity over the step.
    const double gain = lag_s_ * (1 - keep);
    state_.x_m += in.vxc_mps * dt_s + (vx0 - in.vxc_mps) * gain;
    state_.z_m += in.vzc_mps * dt_s + (vz0 - in.vzc_mps) * gain;
  } else {
    state_.vx_mps = in.vxc_mps;  // eq. (1)
    state_.vz_mps = in.vzc_mps;  // eq. (2)
    state_.x_m += in.vxc_mps * dt_s;
    state_.z_m += in.vzc_mps * dt_s;
  }
  // Shown at the trim attitude of its velocity: only for the log and the renderer.
  const double dt_theta = in.theta_rad - state_.theta_rad;
  state_.q_radps = dt_s > 0 ? dt_theta / dt_s : 0;
  state_.theta_rad = in.theta_rad;
}

GroundContact PointMassPlant::Ground() const {
  const double h_m = -state_.z_m;
  return {h_m <= 0, 0.0, std::max(0.0, -h_m), std::max(0.0, h_m)};
}

}  // namespace vtol::plant
