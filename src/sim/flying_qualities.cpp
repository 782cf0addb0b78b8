#include "sim/flying_qualities.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "base/log_schema.h"

namespace vtol::sim {
namespace {

PhaseQualities& PhaseNamed(FlyingQualities& fq, const char* phase, double t_s) {
  if (phase != fq.last_phase) {
    fq.last_phase = phase;
    fq.last_index = 0;
    while (fq.last_index < fq.phases.size() && fq.phases[fq.last_index].phase != phase) {
      ++fq.last_index;
    }
    if (fq.last_index == fq.phases.size()) fq.phases.push_back({phase, t_s});
  }
  return fq.phases[fq.last_index];
}

void Widen(PhaseQualities& into, const PhaseQualities& p) {
  into.duration_s += p.duration_s;
  into.theta_max_deg = std::max(into.theta_max_deg, p.theta_max_deg);
  into.theta_min_deg = std::min(into.theta_min_deg, p.theta_min_deg);
  into.theta_off_trim_max_deg = std::max(into.theta_off_trim_max_deg, p.theta_off_trim_max_deg);
  into.q_max_dps = std::max(into.q_max_dps, p.q_max_dps);
  into.ax_max_mps2 = std::max(into.ax_max_mps2, p.ax_max_mps2);
  into.az_max_mps2 = std::max(into.az_max_mps2, p.az_max_mps2);
  into.jerk_max_mps3 = std::max(into.jerk_max_mps3, p.jerk_max_mps3);
}

}  // namespace

void AccumulateQualities(FlyingQualities& fq, const QualitySample& s) {
  PhaseQualities& p = PhaseNamed(fq, s.phase, s.t_s);
  p.theta_max_deg = std::max(p.theta_max_deg, s.theta_deg);
  p.theta_min_deg = std::min(p.theta_min_deg, s.theta_deg);
  p.q_max_dps = std::max(p.q_max_dps, std::abs(s.q_dps));
  if (s.airborne) {
    p.theta_off_trim_max_deg =
        std::max(p.theta_off_trim_max_deg, std::abs(s.theta_deg - s.theta_trim_deg));
  }
  if (s.dt_s <= 0) return;
  p.duration_s += s.dt_s;
  const double ax = (s.vx_mps - s.vx_before_mps) / s.dt_s;
  const double az = (s.vz_mps - s.vz_before_mps) / s.dt_s;
  p.ax_max_mps2 = std::max(p.ax_max_mps2, std::abs(ax));
  p.az_max_mps2 = std::max(p.az_max_mps2, std::abs(az));
  if (fq.has_acceleration) {
    const double jerk = std::hypot(ax - fq.ax_mps2, az - fq.az_mps2) / s.dt_s;
    p.jerk_max_mps3 = std::max(p.jerk_max_mps3, jerk);
  }
  fq.has_acceleration = true;
  fq.ax_mps2 = ax;
  fq.az_mps2 = az;
}

PhaseQualities AirborneQualities(const FlyingQualities& fq) {
  PhaseQualities all;
  all.phase = "airborne";
  if (!fq.phases.empty()) all.t0_s = fq.phases.front().t0_s;  // a run starts in the air
  for (const PhaseQualities& p : fq.phases) {
    if (p.phase != base::kOnGroundPhase) Widen(all, p);
  }
  return all;
}

}  // namespace vtol::sim
