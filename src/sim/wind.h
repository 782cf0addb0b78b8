// Winds of TR-64 Table 4: constant components plus a linear shear with altitude,
// W_x = a + b h (runs 21-22). Positive W_x blows toward +x (a tailwind on the approach);
// positive W_z blows down (z is positive down).
#pragma once

namespace vtol::sim {

struct WindModel {
  double wx_mps = 0;  // a
  double wz_mps = 0;
  double wx_shear_per_s = 0;  // b, with h in m
};

struct Wind {
  double wx_mps = 0;
  double wz_mps = 0;
};

inline Wind WindAt(const WindModel& w, double altitude_m) {
  return {w.wx_mps + w.wx_shear_per_s * altitude_m, w.wz_mps};
}

}  // namespace vtol::sim
