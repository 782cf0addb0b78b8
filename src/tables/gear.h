// Landing gear of the rigid body for touchdown (a vehicle file's [gear]). TR-64 gives no
// gear; the YHC-1A's are our CH-46-type estimates (docs/VEHICLES.md).
#pragma once

namespace vtol::tables {

struct GearData {
  double fore_x_m = 0;  // body x of the fore gear, from the c.g. (forward positive)
  double aft_x_m = 0;   // body x of the aft gear
  double z_m = 0;       // body z of the tyres' bottom, below the c.g.
  double wheel_radius_m = 0;
  double stiffness_N_per_m = 0;  // per gear leg
  double damping_Ns_per_m = 0;   // per gear leg
  double friction = 0;           // tyre-runway friction coefficient
};

}  // namespace vtol::tables
