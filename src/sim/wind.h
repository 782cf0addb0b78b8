// The steady wind: TR-64 Table 4's constant components plus a linear shear with altitude,
// W_x = a + b h (runs 21-22), plus an optional table of W_x and W_z against altitude (and
// range), added to them. Positive W_x blows toward +x (a tailwind on the approach); positive
// W_z blows down (z is positive down). Gusts and turbulence come on top (sim/gusts.h,
// sim/turbulence_field.h).
#pragma once

#include <vector>

namespace vtol::sim {

// W_x and W_z at the breakpoints of altitude (and, if x_m is not empty, of range), linearly
// interpolated between them and held at the edge value beyond them. With range breakpoints,
// wx_mps and wz_mps hold one row of h_m.size() values per range, row after row.
struct WindProfile {
  std::vector<double> h_m;  // strictly increasing; empty: no profile
  std::vector<double> x_m;  // strictly increasing, or empty: the wind depends on h only
  std::vector<double> wx_mps, wz_mps;
};

struct WindModel {
  double wx_mps = 0;  // a
  double wz_mps = 0;
  double wx_shear_per_s = 0;  // b, with h in m
  WindProfile profile;
};

struct Wind {
  double wx_mps = 0;
  double wz_mps = 0;
};

// The profile's wind at (x, h); zero if it has no breakpoints.
Wind ProfileWindAt(const WindProfile& p, double x_m, double altitude_m);

inline Wind WindAt(const WindModel& w, double x_m, double altitude_m) {
  Wind wind{w.wx_mps + w.wx_shear_per_s * altitude_m, w.wz_mps};
  if (!w.profile.h_m.empty()) {
    const Wind p = ProfileWindAt(w.profile, x_m, altitude_m);
    wind.wx_mps += p.wx_mps;
    wind.wz_mps += p.wz_mps;
  }
  return wind;
}

// The height of the windsock by the runway, where MIL-F-8785C measures W20: 20 ft.
inline constexpr double kWindsockHeight_m = 6.096;

}  // namespace vtol::sim
