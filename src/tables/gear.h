// Landing gear of the rigid body for touchdown (tables/gear_assumed.csv). TR-64 gives no
// gear; these are our CH-46-type estimates, documented in tables/README.md.
#pragma once

#include <filesystem>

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

// Throws InputError on a missing or malformed file or a non-physical value.
GearData LoadGear(const std::filesystem::path& path);

}  // namespace vtol::tables
