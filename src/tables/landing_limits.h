// The limits a touchdown is judged by (a vehicle file's [touchdown]; sources in
// docs/VEHICLES.md).
#pragma once

namespace vtol::tables {

struct LandingLimits {
  double limit_drop_height_m = 0;  // 14 CFR 29.725(a)
  double reserve_drop_factor = 0;  // 14 CFR 29.727(a)
  double rotor_lift_ratio = 0;     // 14 CFR 29.473(a)
  double max_ground_speed_mps = 0;
  double min_pitch_deg = 0, max_pitch_deg = 0;              // beyond: a hard landing
  double crash_min_pitch_deg = 0, crash_max_pitch_deg = 0;  // beyond: a crash
};

}  // namespace vtol::tables
