// Judged touchdowns: a landing is `landed`, a `hard-landing` or `crashed`, from the sink
// rate, ground speed and pitch attitude at the first runway contact and the peak gear load
// and the tyres' depth until rest, against limits taken from the landing-gear rules of
// transport-category rotorcraft (a vehicle file's [touchdown]; docs/MODEL.md, "Judged touchdowns").
#pragma once

#include <string>

#include "tables/gear.h"
#include "tables/landing_limits.h"

namespace vtol::sim {

enum class LandingOutcome { kLanded, kHardLanding, kCrashed };
const char* ToString(LandingOutcome o);  // "landed", "hard-landing", "crashed"

// The limits in the quantities a run measures, derived once from the file and the gear.
struct LandingCriteria {
  tables::LandingLimits limits;
  double limit_sink_mps = 0;    // free fall from the limit drop height
  double reserve_sink_mps = 0;  // free fall from reserve_drop_factor times it
  double limit_load_N = 0;      // peak gear load of the limit drop (PeakDropLoad)
  double reserve_load_N = 0;    // and of the reserve-energy drop
  // The wheel radius: a tyre deeper in the runway has its axle at the surface, the gear
  // bottomed out (a gear too soft to carry the weight sinks through the runway).
  double max_penetration_m = 0;
};
LandingCriteria MakeLandingCriteria(const tables::LandingLimits& limits,
                                    const tables::GearData& gear, double mass_kg,
                                    double gravity_mps2);

// The peak total force of both gear legs when `mass_kg` meets the runway level at sink_mps
// with rotor lift lift_ratio times its weight: the drop test of 14 CFR 29.725 on our
// spring-damper gear, integrated until the rebound.
double PeakDropLoad(const tables::GearData& gear, double mass_kg, double gravity_mps2,
                    double sink_mps, double lift_ratio);

struct ContactMeasures {
  double sink_mps = 0;              // V_z at the first contact (positive descending)
  double ground_speed_mps = 0;      // |V_x| at the first contact
  double theta_rad = 0;             // pitch attitude at the first contact
  double peak_gear_load_N = 0;      // from the contact until rest (0: no gear modelled)
  std::string fault_after_contact;  // why the run ended early after contact; "" if it did not
  double max_penetration_m = 0;     // the deepest tyre below the runway until rest
};

struct LandingJudgement {
  LandingOutcome outcome = LandingOutcome::kLanded;
  std::string reason;  // every limit exceeded, with its value and its source; "" if landed
};

LandingJudgement JudgeLanding(const ContactMeasures& m, const LandingCriteria& c);

}  // namespace vtol::sim
