// Where the landing gear's tyres are for a body in a given state.
#pragma once

#include <algorithm>
#include <cmath>

#include "plant/kinematics.h"
#include "tables/gear.h"

namespace vtol::plant {

// The height of the lowest tyre bottom above the runway (h = 0): for a tyre at body x
// `bx`, h + bx sin(theta) - z_gear cos(theta).
inline double LowestTyreHeight(const Kinematics& k, const tables::GearData& gear) {
  double lowest_m = INFINITY;
  for (double bx : {gear.fore_x_m, gear.aft_x_m}) {
    lowest_m =
        std::min(lowest_m, -k.z_m + bx * std::sin(k.theta_rad) - gear.z_m * std::cos(k.theta_rad));
  }
  return lowest_m;
}

// The farthest a tyre bottom is from the c.g. at any attitude: above this height the gear
// cannot reach the runway, whatever theta.
inline double GearReach(const tables::GearData& gear) {
  const double bx = std::max(std::abs(gear.fore_x_m), std::abs(gear.aft_x_m));
  return std::sqrt(bx * bx + gear.z_m * gear.z_m);
}

}  // namespace vtol::plant
