// The frequency response of a loop broken at one control and its stability margins. The
// linear model flies input u in place of the FCS's value y of it (LinearModel): y = G(s) u
// with G = C (sI - A)^-1 B + D, and closing the loop, u = y, leaves 1 - G(s). The return
// ratio is L = -G, so the loop is stable by the Nyquist criterion on 1 + L, as usual: the
// gain margin is 1/|L| where L crosses the negative real axis, the phase margin 180 deg +
// arg L where |L| = 1.
#pragma once

#include <complex>
#include <optional>
#include <vector>

#include "analysis/linear_model.h"

namespace vtol::analysis {

// L(jw) of `broken`'s single input-output loop.
std::complex<double> ReturnRatio(const LinearModel& broken, double w_radps);

struct FrequencyResponse {
  std::vector<double> w_radps;
  std::vector<double> magnitude_db;  // 20 log10 |L|
  std::vector<double> phase_deg;     // arg L, unwrapped along w from its value in (-360, 0]
};

// At `points` frequencies spaced evenly in log w from w_min to w_max.
FrequencyResponse ComputeFrequencyResponse(const LinearModel& broken, double w_min_radps,
                                           double w_max_radps, int points);

struct Crossover {
  double w_radps = 0;
  double margin = 0;  // gain margin [dB] at a phase crossover, phase margin [deg] at a gain one
};

struct LoopMargins {
  std::vector<Crossover> phase_crossovers;  // L on the negative real axis: -20 log10 |L|
  std::vector<Crossover> gain_crossovers;   // |L| = 1: 180 + arg L in (-180, 180]
  // The smallest of each in size (the one the loop is closest to instability by); none
  // without a crossover (an infinite margin). A negative gain margin is a gain reduction:
  // the loop is unstable with its gain that much lower (an open loop with unstable poles).
  std::optional<Crossover> gain_margin() const;
  std::optional<Crossover> phase_margin() const;
  int unstable_open_loop_poles = 0;  // of A: with any, the margins need the Nyquist count
};

// Every crossover between w_min and w_max, found on a grid of `points` log-spaced
// frequencies and refined by bisection, and one at w = 0 where L(0) is finite and negative.
LoopMargins ComputeMargins(const LinearModel& broken, double w_min_radps, double w_max_radps,
                           int points = 4000);

}  // namespace vtol::analysis
