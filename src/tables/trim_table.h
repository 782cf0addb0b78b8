// Trim values, fuel flow and stability derivatives of the YHC-1A (Tables B-II..B-IV),
// converted to SI and interpolated bilinearly in forward speed and rate of descent.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

namespace vtol::tables {

// One row of stability derivatives: the force per unit mass (X/m, Z/m) or the moment per
// unit inertia (M/Iyy) per unit perturbation of U, W, q, delta_e and delta_c.
//   X/m, Z/m:  u, w in 1/s;  q in (m/s^2)/(rad/s);  de, dc in (m/s^2)/cm
//   M/Iyy:     u, w in (rad/s^2)/(m/s);  q in 1/s;  de, dc in (rad/s^2)/cm
struct Derivatives {
  double u = 0, w = 0, q = 0, de = 0, dc = 0;
};

// The trim flight condition and linear model at one (forward speed, rate of descent).
struct TrimPoint {
  double theta_o_rad = 0;     // trim pitch attitude, nose-up positive
  double de_o_cm = 0;         // trim longitudinal stick
  double dc_o_cm = 0;         // trim collective stick
  double fuel_flow_kgps = 0;  // f of eq. (26)
  Derivatives x_per_m;        // X_u/m ... X_dc/m
  Derivatives z_per_m;        // Z_u/m ... Z_dc/m
  Derivatives m_per_iyy;      // M_u/Iyy ... M_dc/Iyy
};

struct TrimLookup {
  TrimPoint trim;
  bool outside = false;  // the speed or the rate of descent lay outside the grid (clamped)
};

class TrimTable {
 public:
  // Loads the three files (any order); each holds one rate of descent at every forward
  // speed, and all must share the same speeds. Throws InputError on any defect.
  static TrimTable Load(const std::vector<std::filesystem::path>& files);

  // Bilinear in forward speed V_x and rate of descent V_z (both m/s, V_z > 0 descending);
  // clamps outside the grid.
  TrimLookup Lookup(double vx_mps, double vz_mps) const;

  const std::vector<double>& speeds_mps() const { return speeds_mps_; }
  const std::vector<double>& descent_rates_mps() const { return descent_rates_mps_; }
  // The stored point at breakpoint (speed index i, descent-rate index j), in SI.
  const TrimPoint& At(std::size_t i, std::size_t j) const {
    return points_[j * speeds_mps_.size() + i];
  }

 private:
  std::vector<double> speeds_mps_;
  std::vector<double> descent_rates_mps_;
  std::vector<TrimPoint> points_;  // descent-rate major
};

// Field-wise linear blend, a + (b - a) t.
TrimPoint Blend(const TrimPoint& a, const TrimPoint& b, double t);

}  // namespace vtol::tables
