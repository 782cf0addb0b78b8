#include "sim/gusts.h"

#include "sim/turbulence.h"

namespace vtol::sim {

Wind GustsAt(const std::vector<DiscreteGust>& gusts, double t_s, double x_m) {
  Wind w;
  for (const DiscreteGust& g : gusts) {
    const double into = (g.start == DiscreteGust::Start::kRange ? x_m : t_s) - g.start_at;
    const double v = OneMinusCosineGust(g.amplitude_mps, g.length, into);
    (g.axis == DiscreteGust::Axis::kX ? w.wx_mps : w.wz_mps) += v;
  }
  return w;
}

}  // namespace vtol::sim
