#include "sim/navigation.h"

#include <algorithm>
#include <cmath>

#include "base/philox.h"

namespace vtol::sim {
namespace {

// The Philox key's second word for navigation errors (sim/turbulence_field.cpp has its own).
constexpr std::uint64_t kNavigationStream = 0x6e61766967ULL;  // "navig"
// The counter's second word: the drift's draws and the white-noise samples.
constexpr std::uint64_t kDriftDraws = 0, kNoiseDraws = 1;

std::array<const SensorErrors*, 4> Axes(const NavigationDef& def) {
  return {&def.x, &def.h, &def.vx, &def.vz};
}

std::array<double, 4> Normals(const NavigationDef& def, std::int64_t index, std::uint64_t what) {
  return base::StandardNormals({static_cast<std::uint64_t>(index), what, 0, 0},
                               {static_cast<std::uint64_t>(def.seed), kNavigationStream});
}

NavAxes TruthOf(const plant::Kinematics& k) {
  return {k.x_m, -k.z_m, k.vx_mps, k.vz_mps};
}

// The error of the measurement taken at `step`, with the drift of that step.
NavAxes ErrorAt(const NavigationDef& def, const NavAxes& drift, std::int64_t step, double dt_s) {
  const std::array<double, 4> noise = Normals(def, step / NoiseHoldSteps(def, dt_s), kNoiseDraws);
  const auto axes = Axes(def);
  NavAxes e{};
  for (std::size_t i = 0; i < 4; ++i)
    e[i] = axes[i]->bias + drift[i] + axes[i]->noise_sd * noise[i];
  return e;
}

NavAxes Measured(const NavAxes& error, const plant::Kinematics& truth) {
  const NavAxes t = TruthOf(truth);
  return {t[0] + error[0], t[1] + error[1], t[2] + error[2], t[3] + error[3]};
}

}  // namespace

bool NavigationDef::On() const {
  for (const SensorErrors* e : Axes(*this)) {
    if (e->bias != 0 || e->noise_sd != 0 || e->drift_sd != 0) return true;
  }
  return delay_s > 0;
}

std::int64_t DelaySteps(const NavigationDef& def, double dt_s) {
  return std::llround(def.delay_s / dt_s);
}

std::int64_t NoiseHoldSteps(const NavigationDef& def, double dt_s) {
  // Held in double until it is known to fit: a rate of one sample a run or less is one.
  const double steps = std::round(1 / (def.noise_hz * dt_s));
  return steps < 1      ? 1
         : steps > 1e15 ? static_cast<std::int64_t>(1e15)
                        : static_cast<std::int64_t>(steps);
}

NavigationState StartNavigation(const NavigationDef& def, const plant::Kinematics& truth,
                                double dt_s) {
  NavigationState s;
  const std::array<double, 4> n = Normals(def, 0, kDriftDraws);
  const auto axes = Axes(def);
  for (std::size_t i = 0; i < 4; ++i) s.drift[i] = axes[i]->drift_sd * n[i];
  s.error = ErrorAt(def, s.drift, 0, dt_s);
  s.recent.assign(static_cast<std::size_t>(DelaySteps(def, dt_s) + 1), Measured(s.error, truth));
  return s;
}

void AdvanceNavigation(const NavigationDef& def, std::int64_t step, const plant::Kinematics& truth,
                       double dt_s, NavigationState& state) {
  const std::array<double, 4> n = Normals(def, step, kDriftDraws);
  const auto axes = Axes(def);
  for (std::size_t i = 0; i < 4; ++i) {
    if (axes[i]->drift_sd == 0) continue;
    // b[k+1] = phi b[k] + sigma sqrt(1 - phi^2) n: stationary variance sigma^2, and the
    // autocorrelation e^(-|t|/tau) of the continuous process at every lag.
    const double phi = std::exp(-dt_s / axes[i]->drift_tau_s);
    state.drift[i] = phi * state.drift[i] + axes[i]->drift_sd * std::sqrt(1 - phi * phi) * n[i];
  }
  state.error = ErrorAt(def, state.drift, step, dt_s);
  state.recent[static_cast<std::size_t>(step) % state.recent.size()] = Measured(state.error, truth);
}

plant::Kinematics Sensed(const NavigationState& state, std::int64_t step,
                         const plant::Kinematics& truth) {
  // Slot (step - delay) mod size is (step + 1) mod size: the oldest kept.
  const NavAxes& m = state.recent[static_cast<std::size_t>(step + 1) % state.recent.size()];
  plant::Kinematics k = truth;
  k.x_m = m[0];
  k.z_m = -m[1];
  k.vx_mps = m[2];
  k.vz_mps = m[3];
  return k;
}

}  // namespace vtol::sim
