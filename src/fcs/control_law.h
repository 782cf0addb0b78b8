// The velocity-command flight control system of TR-64, eqs. (27)-(35): a pure function of
// the gains, the three integrator states, and the measured and commanded motion.
#pragma once

#include "fcs/gains.h"
#include "tables/trim_table.h"

namespace vtol::fcs {

// The integrators of eqs. (27)-(29).
struct FcsState {
  double vx_err_int_m = 0;         // V_xEI = integral of (V_xc - V_x) dt
  double theta_err_int_rad_s = 0;  // theta_EI = integral of theta_E dt
  double vzc_int_m = 0;            // V_zcI = integral of V_zc dt
};

// Control travel limits (the vehicle's [controls]; the YHC-1A's: Table B-I).
struct ControlLimits {
  double de_min_cm = 0, de_max_cm = 0;
  double dc_min_cm = 0, dc_max_cm = 0;
};

struct FcsInput {
  double vxc_mps = 0, vzc_mps = 0;  // guidance commands (V_z positive descending)
  double vx_mps = 0, vz_mps = 0;    // inertial velocity
  double theta_rad = 0, q_radps = 0;
  double z_m = 0;  // z positive down
};

struct FcsOutput {
  double de_cm = 0;  // longitudinal stick, saturated at its travel limits
  double dc_cm = 0;  // collective stick, saturated
  double de_unsaturated_cm = 0, dc_unsaturated_cm = 0;
  double theta_error_rad = 0;  // theta_E of eq. (30)
  FcsState rate;               // time derivative of each integrator, eqs. (27)-(29)
};

// Eqs. (27)-(32). The integrators see the commands and errors whether or not the stick is
// on a limit (no anti-windup: TR-64 describes none; see docs/MODEL.md).
FcsOutput EvaluateFcs(const FcsGains& gains, const ControlLimits& limits, const FcsState& state,
                      const FcsInput& in);

// The integrators of eqs. (27)-(29) after a step of dt_s at the rates `rate` (explicit
// Euler, from the rates at the step's start).
FcsState AdvanceFcs(const FcsState& s, const FcsState& rate, double dt_s);

// Eqs. (33)-(35): integrator values for which the FCS holds the trim controls of `trim`
// when the commands equal the actual velocity, at depth z_m.
FcsState TrimFcsState(const FcsGains& gains, const tables::TrimPoint& trim, double z_m);

}  // namespace vtol::fcs
