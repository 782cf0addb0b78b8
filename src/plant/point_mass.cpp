#include "plant/point_mass.h"

#include <algorithm>
#include <cmath>

#include "plant/gear_geometry.h"

namespace vtol::plant {

PlantState PointMassPlant::Start(const Kinematics& start) const {
  PlantState s;
  s.point = start;
  s.ground = PointMassGround(start, gear_);
  return s;
}

void PointMassPlant::Step(const PlantInput& in, double /*mass_kg*/, double dt_s, PlantState& s) {
  Kinematics& k = s.point;
  if (lag_s_ > 0) {
    // The exact solution of the lag over a step with the command held: no step-size limit.
    const double keep = std::exp(-dt_s / lag_s_);
    const double vx0 = k.vx_mps, vz0 = k.vz_mps;
    k.vx_mps = in.vxc_mps + (vx0 - in.vxc_mps) * keep;
    k.vz_mps = in.vzc_mps + (vz0 - in.vzc_mps) * keep;
    // Position: the integral of that velocity over the step.
    const double gain = lag_s_ * (1 - keep);
    k.x_m += in.vxc_mps * dt_s + (vx0 - in.vxc_mps) * gain;
    k.z_m += in.vzc_mps * dt_s + (vz0 - in.vzc_mps) * gain;
  } else {
    k.vx_mps = in.vxc_mps;  // eq. (1)
    k.vz_mps = in.vzc_mps;  // eq. (2)
    k.x_m += in.vxc_mps * dt_s;
    k.z_m += in.vzc_mps * dt_s;
  }
  // Shown at the trim attitude of its velocity: only for the log and the renderer.
  const double dt_theta = in.theta_rad - k.theta_rad;
  k.q_radps = dt_s > 0 ? dt_theta / dt_s : 0;
  k.theta_rad = in.theta_rad;
  s.ground = PointMassGround(k, gear_);
}

GroundContact PointMassGround(const Kinematics& k, const tables::GearData& gear) {
  const double lowest_m = LowestTyreHeight(k, gear);
  return {lowest_m <= 0, 0.0, std::max(0.0, -lowest_m), std::max(0.0, lowest_m)};
}

}  // namespace vtol::plant
