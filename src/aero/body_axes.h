// The report's frame (docs/ARCHITECTURE.md): x downrange, z down, theta nose-up; body x
// forward, body z down. With theta nose-up the body x axis is (cos, -sin) and body z is (sin, cos)
// in (x, z), which fixes the signs below.
#pragma once

#include <cmath>

namespace vtol::aero {

struct BodyVector {
  double x = 0;  // along body x (forward)
  double z = 0;  // along body z (down)
};

struct EarthVector {
  double x = 0;  // downrange
  double z = 0;  // down
};

// An earth-frame vector resolved on body axes. For a velocity this is eqs. (24)-(25) with
// the sign of the sin(theta) terms fixed for theta nose-up (docs/MODEL.md, "eqs. 24-25").
inline BodyVector ToBodyAxes(const EarthVector& v, double theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return {v.x * c - v.z * s, v.x * s + v.z * c};
}

// The inverse: a body-axis vector (a force) resolved on earth axes.
inline EarthVector ToEarthAxes(const BodyVector& b, double theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return {b.x * c + b.z * s, -b.x * s + b.z * c};
}

}  // namespace vtol::aero
