// The flying qualities of a run, phase by phase: the attitudes, pitch rate, accelerations
// and jerk the helicopter flew, which a reviewer holds against TR-64's promise of flights
// "in the vicinity of trim" (its reason for the near-trim model of eqs. 20-22).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vtol::sim {

// The extremes of one phase (the log's `phase` column). The accelerations are the plant's:
// the change of its inertial velocity over each step divided by the step, earth axes (x
// downrange, z down), exactly what the integrator applied; the jerk is the change of that
// acceleration vector between consecutive steps divided by the step. Both are attributed
// to the phase of the state the step ends in, so the step that meets the runway is
// on-ground; attitudes and rates to the phase of each state.
struct PhaseQualities {
  std::string phase;
  double t0_s = 0;        // the first state in the phase
  double duration_s = 0;  // the steps that ended in it
  double theta_max_deg = -1e300, theta_min_deg = 1e300;
  // Largest |theta - theta_o|, theta_o the trim attitude of Tables B-II..B-IV at the
  // look-up velocity; airborne states only (on the runway the gear sets the attitude).
  double theta_off_trim_max_deg = 0;
  double q_max_dps = 0;                     // largest |q|
  double ax_max_mps2 = 0, az_max_mps2 = 0;  // largest |a_x|, |a_z|
  double jerk_max_mps3 = 0;                 // largest |da/dt|
};

// One logged state, with the step that led to it (dt_s = 0 for the first state: no step).
struct QualitySample {
  const char* phase = "";
  double t_s = 0;
  double theta_deg = 0, q_dps = 0;
  bool airborne = true;
  double theta_trim_deg = 0;  // theta_o at the state's look-up velocity
  double dt_s = 0;
  double vx_before_mps = 0, vz_before_mps = 0;  // the inertial velocity the step began with
  double vx_mps = 0, vz_mps = 0;                // and ended with (the state's)
};

struct FlyingQualities {
  std::vector<PhaseQualities> phases;  // in the order first flown
  // The last sample's phase (its literal, to skip the search by name), and the last step's
  // acceleration, for the next one's jerk.
  const char* last_phase = nullptr;
  std::size_t last_index = 0;
  bool has_acceleration = false;
  double ax_mps2 = 0, az_mps2 = 0;
};

// Adds a state (and the step to it) to the figures of its phase.
void AccumulateQualities(FlyingQualities& fq, const QualitySample& s);

// The extremes over every phase but the runway's (base::kOnGroundPhase): the flight.
// Named "airborne", starting at the first phase's start.
PhaseQualities AirborneQualities(const FlyingQualities& fq);

}  // namespace vtol::sim
