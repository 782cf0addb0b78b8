// The nominal approach of TR-64 Figure 5, from x = -3500 m to touchdown, as a chain of
// constant-jerk pieces: level flight, a constant-vertical-acceleration transition to the
// glide path, the constant-rate descent, the flare (a constant vertical acceleration)
// levelling off while the horizontal deceleration, ramped in and out, goes on to the hold
// speed, the hold at 5 m/s, a final deceleration of the same kind to hover above x = 0, a
// hover, and the vertical descent to touchdown. Position and velocity are continuous at
// every boundary, and the horizontal acceleration too. Values the report does not give are
// derived so the path is continuous and ends at x = 0, h = 0 (docs/MODEL.md lists them).
#pragma once

#include <string>
#include <vector>

namespace vtol::guidance {

struct NominalParams {
  double start_x_m = -3500;
  double start_h_m = 250;
  double cruise_vx_mps = 25;
  double transition_start_x_m = -3000;
  double transition_end_x_m = -2600;
  double glide_vz_mps = 2.5;  // -0.1 rad flight path at 25 m/s (V_z positive descending)
  double flare_start_h_m = 30;
  double flare_end_h_m = 10;
  double hold_vx_mps = 5;
  double hold_s = 20;
  // Our choice: the flare's horizontal deceleration, 4.7 degrees of pitch above trim, about
  // the least that leaves room for the hold and a final deceleration before x = 0.
  double flare_decel_mps2 = 0.8;
  // Our choice: the horizontal decelerations (to the hold speed, and from it to hover) ramp
  // in and out over this time, so the attitude they take changes at under 1 degree/s.
  double decel_ramp_s = 5;
  double hover_s = 5;                     // our choice: settle over the spot before descending
  double descent_vz_mps = 0.3;            // our choice: vertical descent rate to touchdown
  double descent_onset_accel_mps2 = 0.1;  // our choice: from hover to the descent rate
};

// Whether the approach part of `p` (start, cruise, transition, glide, flare start: what
// TR-64's Table 3 was computed along) is the report's. The terminal phases' parameters
// (flare end, hold, hover, descent) do not enter it.
bool IsReportApproach(const NominalParams& p);

// One constant-jerk piece: the state at its start, its accelerations there and its jerks.
// A phase of the approach may be several pieces of the same name (the flare's ramps).
struct NominalPhase {
  const char* name = "";  // a string literal: logs keep it beyond the trajectory's life
  double t0_s = 0, duration_s = 0;
  double x0_m = 0, z0_m = 0, vx0_mps = 0, vz0_mps = 0;  // z down, V_z descending
  double ax_mps2 = 0, az_mps2 = 0;
  double jx_mps3 = 0;  // horizontal jerk (the vertical accelerations are piecewise constant)
};

struct NominalState {
  double t_s = 0, x_m = 0, z_m = 0, vx_mps = 0, vz_mps = 0, ax_mps2 = 0, az_mps2 = 0;
  int phase = 0;  // index into NominalTrajectory::phases()
};

class NominalTrajectory {
 public:
  // Throws InputError if the parameters admit no continuous path ending at x = 0.
  explicit NominalTrajectory(const NominalParams& p = {});

  NominalState AtTime(double t_s) const;  // clamps to [0, end]
  // For the range-indexed part (x increases strictly until hover): the state where the
  // path passes x_m; clamps outside [start, hover].
  NominalState AtRange(double x_m) const;

  const std::vector<NominalPhase>& phases() const { return phases_; }
  const NominalParams& params() const { return params_; }
  double duration_s() const;
  // The time the path reaches x = x_m (range-indexed part).
  double TimeAtRange(double x_m) const;
  // Index of the phase the path is in where it passes x_m (range-indexed part: the phases
  // before the hover); clamps outside them.
  int PhaseAtRange(double x_m) const;
  // Index of the first phase named `name`; throws std::out_of_range if none.
  int PhaseIndex(const std::string& name) const;
  // The range where the flare starts (start-flare, where TR-64 takes the terminal errors).
  double FlareStartX() const { return phases_[static_cast<std::size_t>(PhaseIndex("flare"))].x0_m; }

 private:
  NominalParams params_;
  std::vector<NominalPhase> phases_;
  int hover_phase_ = 0;  // PhaseIndex("hover"), looked up once
};

}  // namespace vtol::guidance
