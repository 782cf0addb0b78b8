// A run's continuous turbulence: the u_g (along x) and w_g (down) gusts of sim/turbulence.h,
// with MIL-F-8785C's low-altitude intensities and scale lengths at the aircraft's altitude
// (or the scene's own), flown through at the air-relative speed, seeded per run.
//
// The filters run in time normalized by T = L / V, so that their state means the same at
// every speed and altitude: one step of dt is a step of delta = V dt / L in normalized
// time, and the gust is sigma(h) times the unit-variance filter's output. The exact
// discretization depends on delta alone; it is computed for delta on a grid 1 % apart in
// log(delta) (the flown speed within 0.5 % of V) and kept for the run (GustFilters).
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "sim/turbulence.h"
#include "sim/wind.h"

namespace vtol::sim {

struct TurbulenceDef {
  enum class Model { kOff, kDryden, kVonKarman } model = Model::kOff;
  // W20 by name (15, 30, 45 kt) or in m/s; one of them, unless both sigmas are given.
  std::optional<TurbulenceIntensity> intensity;
  std::optional<double> w20_mps;
  // Explicit intensities and scale lengths, each in place of the altitude's.
  std::optional<double> sigma_u_mps, sigma_w_mps, scale_u_m, scale_w_m;
  double seed = 1;  // a whole number: the same seed, the same gusts
  // The least speed the field is flown through at: below it (near the hover) the frozen
  // field would stand still and the gusts freeze (docs/MODEL.md).
  double min_speed_mps = 5;

  bool On() const { return model != Model::kOff; }
  TurbulenceForm Form() const {
    return model == Model::kVonKarman ? TurbulenceForm::kVonKarman : TurbulenceForm::kDryden;
  }
};

// The intensities and scale lengths at an altitude: the scene's, or MIL-F-8785C's.
TurbulenceScales ScalesAt(const TurbulenceDef& def, double altitude_m);

// The filters' states (normalized time, unit variance), and the gusts they make at the
// altitude of the step they were advanced to.
struct TurbulenceState {
  GustState u{}, w{};
  Wind gust;  // u_g along +x, w_g down
};

// The exact discretizations of one run's filters, by the grid point of delta.
class GustFilters {
 public:
  explicit GustFilters(TurbulenceForm form);
  const GustFilter& For(GustAxis axis, double delta);
  // The unit-variance gust of a state (its output map does not depend on delta).
  double Output(GustAxis axis, const GustState& x) const;
  // Its stationary distribution's Cholesky factor (nor does that).
  const GustFilter& Reference(GustAxis axis) const;

 private:
  TurbulenceForm form_;
  GustFilter reference_u_, reference_w_;  // at delta = 1
  std::map<long, GustFilter> u_, w_;
};

// The turbulence already developed at the start (at altitude_m): a draw from the filters'
// stationary distribution.
TurbulenceState StartTurbulence(const TurbulenceDef& def, const GustFilters& filters,
                                double altitude_m);

// The state at step `step` (>= 1) from the one before: the step flown at `speed_mps` (the
// air-relative speed at its start, held at min_speed_mps) over dt, through the scale
// lengths of `altitude_m` (the step's end), whose intensities the gusts then have.
TurbulenceState AdvanceTurbulence(const TurbulenceDef& def, GustFilters& filters,
                                  const TurbulenceState& state, std::int64_t step,
                                  double altitude_m, double speed_mps, double dt_s);

}  // namespace vtol::sim
