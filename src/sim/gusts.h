// Discrete gusts: any number of "1-cosine" gusts (sim/turbulence.h, OneMinusCosineGust), each
// along x or z, starting at a range (and shaped over a length flown past it) or at a time
// (and shaped over a duration). They add to the steady wind.
#pragma once

#include <vector>

#include "sim/wind.h"

namespace vtol::sim {

struct DiscreteGust {
  enum class Axis { kX, kZ } axis = Axis::kX;  // W_x (toward +x) or W_z (down)
  enum class Start { kRange, kTime } start = Start::kRange;
  double start_at = 0;       // start_x_m or start_t_s
  double length = 1;         // length_m (range) or duration_s (time)
  double amplitude_mps = 0;  // the peak, at half the length
};

// The gusts' sum at time t and range x.
Wind GustsAt(const std::vector<DiscreteGust>& gusts, double t_s, double x_m);

}  // namespace vtol::sim
