// The equations of motion the ODE rigid body integrates in the air, written out in the
// report's frame: a body in the vertical plane under gravity, an aerodynamic force on body
// axes and a pitching moment. RigidBodyPlant::Step leaves the integration to ODE; this is
// the continuous model behind it, for what needs the rates themselves (the linearization,
// src/analysis/). tests/test_linearize.cpp checks that one ODE step advances by them.
#pragma once

#include "aero/body_axes.h"
#include "plant/kinematics.h"

namespace vtol::plant {

// d/dt of each field of `k`: (V_x, V_z, dV_x/dt, dV_z/dt, q, dq/dt); z and V_z positive
// down, so gravity adds +g to dV_z/dt.
inline Kinematics RigidBodyRates(const Kinematics& k, const aero::BodyVector& force_body_N,
                                 double moment_Nm, double mass_kg, double iyy_kgm2,
                                 double gravity_mps2) {
  const aero::EarthVector f = aero::ToEarthAxes(force_body_N, k.theta_rad);
  return {k.vx_mps,      k.vz_mps,
          f.x / mass_kg, f.z / mass_kg + gravity_mps2,
          k.q_radps,     moment_Nm / iyy_kgm2};
}

}  // namespace vtol::plant
