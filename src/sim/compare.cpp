#include "sim/compare.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace vtol::sim {
namespace {

// The nominal's phases from the hover on: it holds its range there (V_xn = 0), so a range
// no longer tells one instant from another.
bool HoldsRange(const LogRow& row, const guidance::NominalTrajectory& nominal) {
  const auto& phases = nominal.phases();
  for (auto p = phases.begin() + nominal.PhaseIndex("hover"); p != phases.end(); ++p) {
    if (std::string_view(row.phase) == p->name) return true;
  }
  return false;
}

// Samples every part (each against its own origin) every `step` over the span they share.
Comparison Sample(const std::vector<std::span<const LogRow>>& parts,
                  const std::vector<double>& origins, double LogRow::*axis, double step) {
  Comparison c;
  double first = -INFINITY, last = INFINITY;
  for (std::size_t m = 0; m < parts.size(); ++m) {
    if (parts[m].empty()) return c;
    first = std::max(first, parts[m].front().*axis - origins[m]);
    last = std::min(last, parts[m].back().*axis - origins[m]);
  }
  if (parts.empty() || first > last) return c;
  c.state.resize(parts.size());
  for (int i = 0;; ++i) {
    const double at = std::min(first + step * i, last);
    c.grid.push_back(at);
    for (std::size_t m = 0; m < parts.size(); ++m) {
      ComparedState s;
      InterpolateAt(parts[m], axis, origins[m], at, &s);
      c.state[m].push_back(s);
    }
    if (at >= last) break;
  }
  return c;
}

}  // namespace

LogSplit SplitLog(const std::vector<LogRow>& log, const guidance::NominalTrajectory& nominal) {
  LogSplit split;
  auto ends_range = [&](std::size_t i) {
    return HoldsRange(log[i], nominal) || std::string_view(log[i].phase) == kOnGroundPhase ||
           (i > 0 && !(log[i].x_m > log[i - 1].x_m));
  };
  while (split.range_rows < log.size() && !ends_range(split.range_rows)) ++split.range_rows;
  const auto hover =
      std::find_if(log.begin() + static_cast<std::ptrdiff_t>(split.range_rows), log.end(),
                   [&](const LogRow& r) { return HoldsRange(r, nominal); });
  if (hover != log.end()) split.origin_t_s = hover->t_s;
  return split;
}

bool InterpolateAt(std::span<const LogRow> rows, double LogRow::*axis, double origin, double at,
                   ComparedState* out) {
  const auto key = [&](const LogRow& r) { return r.*axis - origin; };
  if (rows.empty() || at < key(rows.front()) || at > key(rows.back())) return false;
  const auto after = std::lower_bound(rows.begin(), rows.end(), at,
                                      [&](const LogRow& r, double v) { return key(r) < v; });
  if (after == rows.begin()) {
    *out = {after->x_m, after->h_m, after->vx_mps, after->vz_mps};
    return true;
  }
  const LogRow& b = *after;
  const LogRow& a = *(after - 1);
  const double f = (at - key(a)) / (key(b) - key(a));
  auto lerp = [f](double va, double vb) { return va + (vb - va) * f; };
  *out = {lerp(a.x_m, b.x_m), lerp(a.h_m, b.h_m), lerp(a.vx_mps, b.vx_mps),
          lerp(a.vz_mps, b.vz_mps)};
  return true;
}

PlantComparison CompareLogs(const std::vector<const std::vector<LogRow>*>& logs,
                            const guidance::NominalTrajectory& nominal, double step_m,
                            double step_s) {
  PlantComparison c;
  std::vector<std::span<const LogRow>> range_parts, time_parts;
  std::vector<double> time_origins;
  for (const auto* log : logs) {
    const LogSplit split = SplitLog(*log, nominal);
    c.splits.push_back(split);
    const std::span<const LogRow> rows(*log);
    range_parts.push_back(rows.first(split.range_rows));
    time_parts.push_back(split.origin_t_s ? rows.subspan(split.range_rows)
                                          : std::span<const LogRow>{});
    time_origins.push_back(split.origin_t_s.value_or(0));
  }
  c.along_range = Sample(range_parts, std::vector<double>(logs.size(), 0.0), &LogRow::x_m, step_m);
  c.against_time = Sample(time_parts, time_origins, &LogRow::t_s, step_s);
  return c;
}

std::vector<ComparedState> MaxDifferences(const Comparison& c) {
  std::vector<ComparedState> out(c.state.size());
  for (std::size_t m = 0; m < c.state.size(); ++m) {
    for (std::size_t i = 0; i < c.grid.size(); ++i) {
      const ComparedState& ref = c.state[0][i];
      const ComparedState& s = c.state[m][i];
      out[m].x_m = std::max(out[m].x_m, std::abs(s.x_m - ref.x_m));
      out[m].h_m = std::max(out[m].h_m, std::abs(s.h_m - ref.h_m));
      out[m].vx_mps = std::max(out[m].vx_mps, std::abs(s.vx_mps - ref.vx_mps));
      out[m].vz_mps = std::max(out[m].vz_mps, std::abs(s.vz_mps - ref.vz_mps));
    }
  }
  return out;
}

}  // namespace vtol::sim
