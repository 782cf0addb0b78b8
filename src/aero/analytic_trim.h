// Equilibrium flight of the Appendix A model: the collective stick dc and fuselage angle of
// attack alpha at which dV/dt = 0 and dgamma/dt = 0 (eqs. ), for a
// given horizontal speed and climb rate. This is how Table A-I column (2) was computed.
#pragma once

#include <string>

#include "aero/analytic.h"

namespace vtol::aero {

enum class AnalyticTrimStatus {
  kConverged,                // a trim within the collective travel of Table B-I
  kOutsideCollectiveTravel,  // the equations balance, but at a dc the stick cannot reach
  kNoTrim,                   // no (alpha, dc) in the search range balances eqs.
  kNoConvergence,            // Newton stalled from a bracketed start (a bug, or a fold)
  kNoInflow,                 // the inflow equation had no solution on the way
};
const char* ToString(AnalyticTrimStatus status);

struct AnalyticTrimSettings {
  int max_iterations = 60;
  double tolerance_g = 1e-10;         // both residual accelerations below this many g
  double alpha_nfp_limit_deg = 60.0;  // search |alpha - alpha_0| within this
  double dc_search_min_in = -20.0;    // collective searched well beyond the travel, so that
  double dc_search_max_in = 40.0;     // "no trim within the travel" can be told apart
};

struct AnalyticTrim {
  AnalyticTrimStatus status = AnalyticTrimStatus::kNoConvergence;
  std::string reason;          // why it failed, or a caveat (approximate inflow below mu = 0.1)
  double v_fps = 0;            // speed along the flight path
  double gamma_rad = 0;        // flight path angle, climbing positive
  double dc_in = 0;            // collective stick
  double alpha_rad = 0;        // FRP angle of attack
  double alpha0_rad = 0;       // NFP to FRP angle used
  double alpha_nfp_rad = 0;    // alpha - alpha_0, the rotor's angle of attack
  double theta_rad = 0;        // pitch attitude of the FRP, alpha + gamma
  AnalyticForces forces;       // at the solution
  PathAccelerations residual;  // dV/dt and V dgamma/dt at the solution (zero in trim)
  int iterations = 0;
  bool ok() const { return status == AnalyticTrimStatus::kConverged; }
};

// Trim at horizontal speed v_horizontal_kts >= 0 and climb rate climb_fpm (positive up).
// A scan along alpha - alpha_0 (with dc balancing eq. A-2 at each angle) brackets the
// trim nearest alpha = alpha_0; Newton's method on (alpha - alpha_0, dc) with a
// central-difference Jacobian and a backtracking line search then polishes it until both
// accelerations of eqs. are below tolerance_g. Never throws; a failure is a status
// with a reason.
AnalyticTrim SolveAnalyticTrim(const AnalyticConstants& k, const AnalyticVariant& variant,
                               double v_horizontal_kts, double climb_fpm,
                               const AnalyticTrimSettings& settings = {});

}  // namespace vtol::aero
