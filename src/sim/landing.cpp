#include "sim/landing.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/units.h"

namespace vtol::sim {

const char* ToString(LandingOutcome o) {
  switch (o) {
    case LandingOutcome::kLanded:
      return "landed";
    case LandingOutcome::kHardLanding:
      return "hard-landing";
    case LandingOutcome::kCrashed:
      return "crashed";
  }
  return "?";
}

double PeakDropLoad(const tables::GearData& gear, double mass_kg, double gravity_mps2,
                    double sink_mps, double lift_ratio) {
  // m x'' = m g (1 - L) - (k x + c x'), both legs, from x = 0, x' = sink until the gear
  // unloads or the mass comes back up; semi-implicit Euler on a step far below the gear's
  // period (2 pi sqrt(m / 2k), about 0.2 s for Table B-I's mass). A level drop on both legs,
  // as 14 CFR 29.725 tests it; a real landing meets the runway aft tyre first (the hover
  // attitude is about +9 deg), one leg taking less than both, so the limit is conservative.
  const double k = 2 * gear.stiffness_N_per_m, c = 2 * gear.damping_Ns_per_m;
  const double dt = 1e-5;
  double x = 0, v = sink_mps, peak = 0;
  for (int i = 0; i < 1000000 && v > -sink_mps; ++i) {
    const double load = std::max(0.0, k * x + c * v);
    peak = std::max(peak, load);
    v += (gravity_mps2 * (1 - lift_ratio) - load / mass_kg) * dt;
    x += v * dt;
    if (x < 0) break;  // left the runway
  }
  return peak;
}

LandingCriteria MakeLandingCriteria(const tables::LandingLimits& limits,
                                    const tables::GearData& gear, double mass_kg,
                                    double gravity_mps2) {
  LandingCriteria c;
  c.limits = limits;
  c.limit_sink_mps = std::sqrt(2 * gravity_mps2 * limits.limit_drop_height_m);
  c.reserve_sink_mps =
      std::sqrt(2 * gravity_mps2 * limits.limit_drop_height_m * limits.reserve_drop_factor);
  c.limit_load_N =
      PeakDropLoad(gear, mass_kg, gravity_mps2, c.limit_sink_mps, limits.rotor_lift_ratio);
  c.reserve_load_N =
      PeakDropLoad(gear, mass_kg, gravity_mps2, c.reserve_sink_mps, limits.rotor_lift_ratio);
  c.max_penetration_m = gear.wheel_radius_m;
  return c;
}

LandingJudgement JudgeLanding(const ContactMeasures& m, const LandingCriteria& c) {
  const tables::LandingLimits& l = c.limits;
  std::vector<std::string> crash, hard;
  if (!m.fault_after_contact.empty()) crash.push_back("after contact, " + m.fault_after_contact);
  if (m.sink_mps > c.reserve_sink_mps) {
    crash.push_back(
        fmt::format("sink rate {:.2f} m/s > {:.2f} m/s (reserve-energy drop, 14 CFR "
                    "29.727)",
                    m.sink_mps, c.reserve_sink_mps));
  } else if (m.sink_mps > c.limit_sink_mps) {
    hard.push_back(fmt::format("sink rate {:.2f} m/s > {:.2f} m/s (limit drop, 14 CFR 29.725)",
                               m.sink_mps, c.limit_sink_mps));
  }
  if (m.peak_gear_load_N > c.reserve_load_N) {
    crash.push_back(fmt::format("peak gear load {:.0f} kN > {:.0f} kN (reserve-energy drop)",
                                m.peak_gear_load_N / 1000, c.reserve_load_N / 1000));
  } else if (m.peak_gear_load_N > c.limit_load_N) {
    hard.push_back(fmt::format("peak gear load {:.0f} kN > {:.0f} kN (limit drop)",
                               m.peak_gear_load_N / 1000, c.limit_load_N / 1000));
  }
  if (m.max_penetration_m > c.max_penetration_m) {
    crash.push_back(
        fmt::format("tyres {:.2f} m into the runway > their radius {:.2f} m (the gear "
                    "bottomed out)",
                    m.max_penetration_m, c.max_penetration_m));
  }
  const double pitch_deg = m.theta_rad * units::kDegPerRad;
  if (pitch_deg < l.crash_min_pitch_deg || pitch_deg > l.crash_max_pitch_deg) {
    crash.push_back(fmt::format("pitch {:.1f} deg outside [{:.0f}, {:.0f}] deg", pitch_deg,
                                l.crash_min_pitch_deg, l.crash_max_pitch_deg));
  } else if (pitch_deg < l.min_pitch_deg || pitch_deg > l.max_pitch_deg) {
    hard.push_back(fmt::format("pitch {:.1f} deg outside [{:.0f}, {:.0f}] deg", pitch_deg,
                               l.min_pitch_deg, l.max_pitch_deg));
  }
  if (m.ground_speed_mps > l.max_ground_speed_mps) {
    hard.push_back(fmt::format("ground speed {:.2f} m/s > {:.2f} m/s", m.ground_speed_mps,
                               l.max_ground_speed_mps));
  }
  LandingJudgement j;
  const auto& why = crash.empty() ? hard : crash;
  j.outcome = !crash.empty()  ? LandingOutcome::kCrashed
              : !hard.empty() ? LandingOutcome::kHardLanding
                              : LandingOutcome::kLanded;
  for (const auto& w : why) j.reason += (j.reason.empty() ? "" : "; ") + w;
  return j;
}

}  // namespace vtol::sim
