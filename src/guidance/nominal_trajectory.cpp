#include "guidance/nominal_trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/input_error.h"

namespace vtol::guidance {
namespace {

NominalState Evaluate(const NominalPhase& p, double t_s, int index) {
  const double tau = std::clamp(t_s - p.t0_s, 0.0, p.duration_s);
  return {p.t0_s + tau,
          p.x0_m + p.vx0_mps * tau + 0.5 * p.ax_mps2 * tau * tau + p.jx_mps3 * tau * tau * tau / 6,
          p.z0_m + p.vz0_mps * tau + 0.5 * p.az_mps2 * tau * tau,
          p.vx0_mps + p.ax_mps2 * tau + 0.5 * p.jx_mps3 * tau * tau,
          p.vz0_mps + p.az_mps2 * tau,
          p.ax_mps2 + p.jx_mps3 * tau,
          p.az_mps2,
          index};
}

// Appends a piece starting where the previous one ends.
void Append(std::vector<NominalPhase>& phases, const char* name, double duration_s, double ax_mps2,
            double az_mps2, double jx_mps3 = 0) {
  NominalPhase p;
  p.name = name;
  p.duration_s = duration_s;
  p.ax_mps2 = ax_mps2;
  p.az_mps2 = az_mps2;
  p.jx_mps3 = jx_mps3;
  if (!phases.empty()) {
    const NominalPhase& prev = phases.back();
    const NominalState end = Evaluate(prev, prev.t0_s + prev.duration_s, 0);
    p.t0_s = end.t_s;
    p.x0_m = end.x_m;
    p.z0_m = end.z_m;
    p.vx0_mps = end.vx_mps;
    p.vz0_mps = end.vz_mps;
  }
  phases.push_back(p);
}

// A horizontal deceleration by dv_mps: ramped in over ramp_s, held at plateau_mps2, ramped
// out over ramp_s. It lasts dv / plateau + ramp_s, and being symmetric it covers the mean of
// its end speeds every second.
struct Deceleration {
  double plateau_mps2 = 0, ramp_s = 0, duration_s = 0;
  Deceleration(double dv_mps, double plateau, double ramp)
      : plateau_mps2(plateau), ramp_s(ramp), duration_s(dv_mps / plateau + ramp) {}
  // The breakpoints of its acceleration (0 and the end included), from its start.
  std::vector<double> Breakpoints() const { return {0, ramp_s, duration_s - ramp_s, duration_s}; }
  // Its acceleration at tau from its start, and its jerk from tau to the next breakpoint.
  double AccelerationAt(double tau) const {
    if (tau >= duration_s) return 0;
    return -plateau_mps2 * std::min({1.0, tau / ramp_s, (duration_s - tau) / ramp_s});
  }
  double JerkAfter(double tau) const {
    if (tau < ramp_s) return -plateau_mps2 / ramp_s;
    if (tau < duration_s - ramp_s) return 0;
    return tau < duration_s ? plateau_mps2 / ramp_s : 0;
  }
};

// Appends the pieces of a deceleration flown together with a constant vertical acceleration
// az for vertical_s: named `during` while the vertical motion lasts, `after` from then on.
void AppendDeceleration(std::vector<NominalPhase>& phases, const Deceleration& d, double vertical_s,
                        double az_mps2, const char* during, const char* after) {
  std::vector<double> t = d.Breakpoints();
  t.push_back(vertical_s);
  std::sort(t.begin(), t.end());
  constexpr double kShortest_s = 1e-9;  // coinciding breakpoints make no piece
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i + 1] - t[i] < kShortest_s) continue;
    const bool vertical = t[i] < vertical_s;
    Append(phases, vertical ? during : after, t[i + 1] - t[i], d.AccelerationAt(t[i]),
           vertical ? az_mps2 : 0, d.JerkAfter(t[i]));
  }
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError("nominal trajectory: " + what);
}

}  // namespace

bool IsReportApproach(const NominalParams& p) {
  const NominalParams r;
  return p.start_x_m == r.start_x_m && p.start_h_m == r.start_h_m &&
         p.cruise_vx_mps == r.cruise_vx_mps && p.transition_start_x_m == r.transition_start_x_m &&
         p.transition_end_x_m == r.transition_end_x_m && p.glide_vz_mps == r.glide_vz_mps &&
         p.flare_start_h_m == r.flare_start_h_m;
}

NominalTrajectory::NominalTrajectory(const NominalParams& p) : params_(p) {
  const double v = p.cruise_vx_mps;
  Require(v > 0 && p.hold_vx_mps > 0 && p.hold_vx_mps < v, "speeds must satisfy 0 < hold < cruise");
  Require(p.start_x_m < p.transition_start_x_m && p.transition_start_x_m < p.transition_end_x_m,
          "ranges must increase: start < transition start < transition end");
  Require(
      p.start_h_m > p.flare_start_h_m && p.flare_start_h_m > p.flare_end_h_m && p.flare_end_h_m > 0,
      "heights must decrease: start > flare start > flare end > 0");
  Require(p.glide_vz_mps > 0 && p.descent_vz_mps > 0 && p.descent_onset_accel_mps2 > 0,
          "descent rates and the onset acceleration must be positive");
  Require(p.decel_ramp_s > 0, "the deceleration ramp must be positive");

  NominalPhase level;
  level.name = "level";
  level.x0_m = p.start_x_m;
  level.z0_m = -p.start_h_m;
  level.vx0_mps = v;
  level.duration_s = (p.transition_start_x_m - p.start_x_m) / v;
  phases_.push_back(level);
  // Transition: V_z from 0 to the glide rate at constant acceleration over the given range.
  const double t_transition = (p.transition_end_x_m - p.transition_start_x_m) / v;
  Append(phases_, "transition", t_transition, 0, p.glide_vz_mps / t_transition);
  // Glide to the flare height.
  const double h_glide_start = -phases_.back().z0_m - 0.5 * p.glide_vz_mps * t_transition;
  Require(h_glide_start > p.flare_start_h_m, "the transition ends below the flare height");
  Append(phases_, "glide", (h_glide_start - p.flare_start_h_m) / p.glide_vz_mps, 0, 0);
  // Flare: V_z to 0 over the height change at constant deceleration. The horizontal
  // deceleration, ramped in at start-flare, is maintained until V_x is the hold speed (TR-64:
  // past the levelling off if need be); after the hold one of the same shape brings it to
  // hover exactly over x = 0. Each covers the mean of its end speeds every second.
  const double t_flare = 2 * (p.flare_start_h_m - p.flare_end_h_m) / p.glide_vz_mps;
  const double v1 = p.hold_vx_mps, ramp = p.decel_ramp_s;
  const Deceleration flare_decel(v - v1, p.flare_decel_mps2, ramp);
  Require(flare_decel.duration_s >= 2 * ramp,
          "the flare's deceleration ramps are longer than its deceleration: a shorter "
          "decel_ramp_s or a smaller flare_decel_mps2");
  const double x_flare_m = phases_.back().x0_m + v * phases_.back().duration_s;
  const double needed_m = (v + v1) / 2 * flare_decel.duration_s + v1 * (p.hold_s + ramp);
  Require(needed_m <= -x_flare_m,
          fmt::format("the flare starts {:.0f} m before x = 0, and its deceleration of {} m/s^2, "
                      "the hold and the shortest final deceleration need {:.0f} m: a larger "
                      "flare_decel_mps2, a shorter hold_s or decel_ramp_s",
                      -x_flare_m, p.flare_decel_mps2, needed_m));
  AppendDeceleration(phases_, flare_decel, t_flare, -p.glide_vz_mps / t_flare, "flare",
                     "deceleration");
  Append(phases_, "hold", p.hold_s, 0, 0);
  const double t_final = 2 * -(phases_.back().x0_m + v1 * p.hold_s) / v1;
  AppendDeceleration(phases_, Deceleration(v1, v1 / (t_final - ramp), ramp), 0, 0, "",
                     "final-deceleration");
  Append(phases_, "hover", p.hover_s, 0, 0);
  // Vertical descent: accelerate to the descent rate, then hold it to the ground.
  const double t_onset = p.descent_vz_mps / p.descent_onset_accel_mps2;
  const double h_onset = 0.5 * p.descent_vz_mps * t_onset;
  Require(h_onset < p.flare_end_h_m, "the descent onset is deeper than the hover height");
  Append(phases_, "descent-onset", t_onset, 0, p.descent_onset_accel_mps2);
  Append(phases_, "descent", (p.flare_end_h_m - h_onset) / p.descent_vz_mps, 0, 0);
  hover_phase_ = PhaseIndex("hover");
}

double NominalTrajectory::duration_s() const {
  return phases_.back().t0_s + phases_.back().duration_s;
}

int NominalTrajectory::PhaseIndex(const std::string& name) const {
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    if (phases_[i].name == name) return static_cast<int>(i);
  }
  throw std::out_of_range("no nominal phase named " + name);
}

NominalState NominalTrajectory::AtTime(double t_s) const {
  std::size_t i = 0;
  while (i + 1 < phases_.size() && t_s >= phases_[i + 1].t0_s) ++i;
  return Evaluate(phases_[i], t_s, static_cast<int>(i));
}

double NominalTrajectory::TimeAtRange(double x_m) const {
  // x(t) increases strictly until the hover; bisect on it.
  double lo = 0, hi = phases_[PhaseIndex("hover")].t0_s;
  if (x_m <= AtTime(lo).x_m) return lo;
  if (x_m >= AtTime(hi).x_m) return hi;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (AtTime(mid).x_m < x_m ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int NominalTrajectory::PhaseAtRange(double x_m) const {
  int phase = 0;
  while (phase + 1 < hover_phase_ && x_m >= phases_[static_cast<std::size_t>(phase + 1)].x0_m) {
    ++phase;
  }
  return phase;
}

NominalState NominalTrajectory::AtRange(double x_m) const {
  return AtTime(TimeAtRange(x_m));
}

}  // namespace vtol::guidance
