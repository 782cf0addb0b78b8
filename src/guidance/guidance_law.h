// The whole guidance: the range-indexed law of eqs. (16)-(17) on a schedule (Table 3 or
// synthesized) down to start-flare, then, if the run goes on to touchdown, the same law
// indexed by time along the nominal's terminal phases (flare, hold, final deceleration,
// hover, vertical descent), where V_x -> 0 makes range useless as independent variable.
#pragma once

#include <optional>
#include <vector>

#include "guidance/nominal_trajectory.h"
#include "guidance/schedule.h"
#include "guidance/synthesis.h"

namespace vtol::guidance {

// The loop that flies the V_x command, as the terminal law allows for it: the FCS of
// eq. (30) tilts the helicopter by K_Vx (e + K_IVx Int e), e = V_xc - V_x, which
// accelerates it at g per radian, so dV_x/dt = (e + K_IVx Int e) / lag_s with
// lag_s = 1 / (g |K_Vx|). Zero lag: a plant that flies its commands (the point masses).
struct VelocityLoop {
  double lag_s = 0;
  double integral_per_s = 0;  // K_IVx
};

// The time-indexed law along GuidanceModel::nominal, after the switch range.
struct TerminalGuidance {
  std::vector<double> gain_times_s;  // from the switch
  std::vector<TimeGainSample> gains;
  // At the same times, the velocity error the loop needs to fly the nominal's acceleration
  // a_xn: e with e + K_IVx Int e = lag a_xn. The law commands V_xn plus it, so the loop
  // follows V_xn instead of lagging it, and its integrator holds just the attitude that
  // the deceleration needs, with nothing to unwind when it ends.
  std::vector<double> vx_lead_mps;
  double t_nominal_at_switch_s = 0;  // the nominal's time at the switch range
};

struct GuidanceModel {
  GuidanceSchedule approach;                 // range-indexed, to its last point
  std::optional<TerminalGuidance> terminal;  // time-indexed, after approach.last_x_m()
  NominalTrajectory nominal;                 // Figure 5's path: names the phase flown
};

// Which law is flying; changes once, when the terminal law takes over.
struct GuidanceState {
  bool terminal = false;
  double t_switch_s = 0;  // when the terminal law's nominal was at the switch range
};

struct GuidanceOutput {
  VelocityCommand command;
  double xn_m = 0, zn_m = 0, vxn_mps = 0, vzn_mps = 0;  // the nominal being flown to
  double cx_per_s = 0, cz_per_s = 0;                    // feedback gains in use
  int phase = 0;  // index into the nominal's phases: by range, then by time (terminal law)
};

TerminalGuidance MakeTerminalGuidance(const NominalTrajectory& nominal, double x_switch_m,
                                      const AxisWeights& x, const AxisWeights& z,
                                      const VelocityLoop& loop_x);

GuidanceOutput EvaluateGuidance(const GuidanceModel& g, const GuidanceState& s, double t_s,
                                double x_m, double z_m);

// The state after this instant: the terminal law takes over once x passes the approach
// schedule's last range, on the nominal from the x it has reached.
GuidanceState AdvanceGuidance(const GuidanceModel& g, const GuidanceState& s, double t_s,
                              double x_m);

}  // namespace vtol::guidance
