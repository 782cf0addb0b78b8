#include "sim/wind.h"

#include <algorithm>
#include <cstddef>

namespace vtol::sim {
namespace {

// The interval of `breaks` that holds v and v's fraction along it, held at the ends.
struct Bracket {
  std::size_t i = 0;
  double f = 0;
};

Bracket BracketOf(const std::vector<double>& breaks, double v) {
  if (breaks.size() < 2 || !(v > breaks.front())) return {0, 0};  // NaN too
  if (v >= breaks.back()) return {breaks.size() - 2, 1};
  const auto upper = std::upper_bound(breaks.begin(), breaks.end(), v);
  const auto i = static_cast<std::size_t>(upper - breaks.begin()) - 1;
  return {i, (v - breaks[i]) / (breaks[i + 1] - breaks[i])};
}

// Linear between row entries j and j+1 of one range's row (both j if there is one column).
double Along(const std::vector<double>& w, std::size_t row, std::size_t columns, Bracket h) {
  const double lo = w[row * columns + h.i];
  if (columns < 2) return lo;
  return lo + (w[row * columns + h.i + 1] - lo) * h.f;
}

double Interpolate(const WindProfile& p, const std::vector<double>& w, double x_m,
                   double altitude_m) {
  const std::size_t columns = p.h_m.size();
  const Bracket h = BracketOf(p.h_m, altitude_m);
  if (p.x_m.size() < 2) return Along(w, 0, columns, h);
  const Bracket x = BracketOf(p.x_m, x_m);
  const double near = Along(w, x.i, columns, h);
  return near + (Along(w, x.i + 1, columns, h) - near) * x.f;
}

}  // namespace

Wind ProfileWindAt(const WindProfile& p, double x_m, double altitude_m) {
  if (p.h_m.empty()) return {};
  return {Interpolate(p, p.wx_mps, x_m, altitude_m), Interpolate(p, p.wz_mps, x_m, altitude_m)};
}

}  // namespace vtol::sim
