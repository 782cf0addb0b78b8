#include "sim/compare.h"

#include <algorithm>
#include <cmath>

namespace vtol::sim {

bool InterpolateAtRange(const std::vector<LogRow>& log, double x_m, StateAtRange* out) {
  if (log.empty() || x_m < log.front().x_m || x_m > log.back().x_m) return false;
  const auto after = std::lower_bound(log.begin(), log.end(), x_m,
                                      [](const LogRow& r, double x) { return r.x_m < x; });
  if (after == log.begin()) {
    *out = {after->h_m, after->vx_mps, after->vz_mps};
    return true;
  }
  const LogRow& b = *after;
  const LogRow& a = *(after - 1);
  const double f = (x_m - a.x_m) / (b.x_m - a.x_m);
  auto at = [f](double va, double vb) { return va + (vb - va) * f; };
  *out = {at(a.h_m, b.h_m), at(a.vx_mps, b.vx_mps), at(a.vz_mps, b.vz_mps)};
  return true;
}

RangeComparison CompareAlongRange(const std::vector<const std::vector<LogRow>*>& logs,
                                  double step_m) {
  RangeComparison c;
  double first = -INFINITY, last = INFINITY;
  for (const auto* log : logs) {
    if (log->empty()) return c;
    first = std::max(first, log->front().x_m);
    last = std::min(last, log->back().x_m);
  }
  c.state.resize(logs.size());
  for (int i = 0;; ++i) {
    const double x = std::min(first + step_m * i, last);
    c.x_m.push_back(x);
    for (std::size_t m = 0; m < logs.size(); ++m) {
      StateAtRange s;
      InterpolateAtRange(*logs[m], x, &s);
      c.state[m].push_back(s);
    }
    if (x >= last) break;
  }
  return c;
}

std::vector<MaxDifference> MaxDifferences(const RangeComparison& c) {
  std::vector<MaxDifference> out(c.state.size());
  for (std::size_t m = 0; m < c.state.size(); ++m) {
    for (std::size_t i = 0; i < c.x_m.size(); ++i) {
      const StateAtRange& ref = c.state[0][i];
      const StateAtRange& s = c.state[m][i];
      out[m].h_m = std::max(out[m].h_m, std::abs(s.h_m - ref.h_m));
      out[m].vx_mps = std::max(out[m].vx_mps, std::abs(s.vx_mps - ref.vx_mps));
      out[m].vz_mps = std::max(out[m].vz_mps, std::abs(s.vz_mps - ref.vz_mps));
    }
  }
  return out;
}

}  // namespace vtol::sim
