#include "fcs/control_law.h"

#include <algorithm>

namespace vtol::fcs {

FcsOutput EvaluateFcs(const FcsGains& g, const ControlLimits& limits, const FcsState& s,
                      const FcsInput& in) {
  FcsOutput out;
  // eq. (30): pitch error from the V_x loop's pitch command, attitude and rate.
  const double theta_command_rad =
      g.k_vx_rad_s_per_m * (in.vxc_mps - in.vx_mps + g.k_ivx_per_s * s.vx_err_int_m);
  out.theta_error_rad = theta_command_rad - in.theta_rad - g.t_q_s * in.q_radps;
  // eq. (31): longitudinal stick.
  out.de_unsaturated_cm =
      g.k_theta_cm_per_rad * (out.theta_error_rad + g.k_itheta_per_s * s.theta_err_int_rad_s);
  // eq. (32): collective stick; K_IVz is Figure 4's K_Z.
  out.dc_unsaturated_cm =
      g.k_vz_cm_s_per_m * (in.vzc_mps - in.vz_mps + g.k_z_per_s * (s.vzc_int_m - in.z_m));
  out.de_cm = std::clamp(out.de_unsaturated_cm, limits.de_min_cm, limits.de_max_cm);
  out.dc_cm = std::clamp(out.dc_unsaturated_cm, limits.dc_min_cm, limits.dc_max_cm);
  // eqs. (27)-(29).
  out.rate.vx_err_int_m = in.vxc_mps - in.vx_mps;
  out.rate.theta_err_int_rad_s = out.theta_error_rad;
  out.rate.vzc_int_m = in.vzc_mps;
  return out;
}

FcsState AdvanceFcs(const FcsState& s, const FcsState& rate, double dt_s) {
  return {s.vx_err_int_m + rate.vx_err_int_m * dt_s,
          s.theta_err_int_rad_s + rate.theta_err_int_rad_s * dt_s,
          s.vzc_int_m + rate.vzc_int_m * dt_s};
}

FcsState TrimFcsState(const FcsGains& g, const tables::TrimPoint& trim, double z_m) {
  FcsState s;
  s.vx_err_int_m = trim.theta_o_rad / (g.k_vx_rad_s_per_m * g.k_ivx_per_s);          // (33)
  s.theta_err_int_rad_s = trim.de_o_cm / (g.k_theta_cm_per_rad * g.k_itheta_per_s);  // (34)
  s.vzc_int_m = trim.dc_o_cm / (g.k_vz_cm_s_per_m * g.k_z_per_s) + z_m;              // (35)
  return s;
}

}  // namespace vtol::fcs
