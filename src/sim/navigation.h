// The navigation system of TR-64's Figure 1, which the report takes as perfect: what the
// guidance and the FCS see of x, h, V_x and V_z. Each axis's measurement is the truth plus
// a bias, a first-order Gauss-Markov drift (standard deviation and time constant) and white
// noise sampled at noise_hz and held between samples; the whole measurement reaches the
// laws delay_s late (a whole number of steps). Seeded per run.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "plant/kinematics.h"

namespace vtol::sim {

struct SensorErrors {
  double bias = 0;
  double noise_sd = 0;  // of each white-noise sample
  double drift_sd = 0;  // the Gauss-Markov drift's stationary standard deviation
  double drift_tau_s = 60;
};

struct NavigationDef {
  // In the units and signs of the log's columns: m, m (altitude, up), m/s, m/s (descending).
  SensorErrors x, h, vx, vz;
  double noise_hz = 10;  // white-noise samples per second (at most one per step)
  double delay_s = 0;
  double seed = 1;  // a whole number

  bool On() const;  // any error at all; if not, the laws see the truth itself
};

// Per axis, in the order x, h, V_x, V_z.
using NavAxes = std::array<double, 4>;

struct NavigationState {
  NavAxes drift{};
  NavAxes error{};  // of the measurement taken at this step: bias + drift + noise
  // The last delay-steps + 1 measurements, measurement k at k % size().
  std::vector<NavAxes> recent;
};

// Steps of the delay (delay_s / dt, rounded) and of each white-noise sample (1 / (noise_hz
// dt), rounded, at least one).
std::int64_t DelaySteps(const NavigationDef& def, double dt_s);
std::int64_t NoiseHoldSteps(const NavigationDef& def, double dt_s);

// The state at the start (step 0): the drift drawn from its stationary distribution, and
// the measurements before the start taken to be the first.
NavigationState StartNavigation(const NavigationDef& def, const plant::Kinematics& truth,
                                double dt_s);
// Step `step` (>= 1): the drift advanced over dt (exactly: e^(-dt/tau) and the matching
// noise), and the measurement of the truth at this step recorded.
void AdvanceNavigation(const NavigationDef& def, std::int64_t step, const plant::Kinematics& truth,
                       double dt_s, NavigationState& state);

// What the laws see at step `step`: the truth with x, z, V_x and V_z replaced by the
// measurement taken delay-steps before.
plant::Kinematics Sensed(const NavigationState& state, std::int64_t step,
                         const plant::Kinematics& truth);

}  // namespace vtol::sim
