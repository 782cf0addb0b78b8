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

// The measurement taken at `step` with the drift of that step.
NavAxes Measure(const NavigationDef& def, const NavAxes& drift, std::int64_t step, double dt_s,
                const plant::Kinematics& truth) {
  const std::array<double, 4> noise = Normals(def, step / NoiseHoldSteps(def, dt_s), kNoiseDraws);
  const auto axes = Axes(def);
  NavAxes m = TruthOf(truth);
  for (std::size_t i = 0; i < 4; ++i)
    m[i] += axes[i]->bias + drift[i] + axes[i]->noise_sd * noise[i];
  return m;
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
  return std::max<std::int64_t>(1, std::llround(1 / (def.noise_hz * dt_s)));
}

NavigationState StartNavigation(const NavigationDef& def, const plant::Kinematics& truth,
                                double dt_s) {
  NavigationState s;
  const std::array<double, 4> n = Normals(def, 0, kDriftDraws);
  const auto axes = Axes(def);
  for (std::size_t i = 0; i < 4; ++i) s.drift[i] = axes[i]->drift_sd * n[i];
  s.recent.assign(static_cast<std::size_t>(DelaySteps(def, dt_s) + 1),
                  Measure(def, s.drift, 0, dt_s, truth));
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
  state.recent[static_cast<std::size_t>(step) % state.recent.size()] =
      Measure(def, state.drift, step, dt_s, truth);
}

NavAxes ErrorNow(const NavigationState& state, std::int64_t step, const plant::Kinematics& truth) {
  const NavAxes& m = state.recent[static_cast<std::size_t>(step) % state.recent.size()];
  const NavAxes t = TruthOf(truth);
  return {m[0] - t[0], m[1] - t[1], m[2] - t[2], m[3] - t[3]};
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
