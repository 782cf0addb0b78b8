#include "analysis/flight_variables.h"

namespace vtol::analysis {

const VariableInfo& Info(StateVar v) {
  static constexpr std::array<VariableInfo, kStateVarCount> kInfo{{
      {"x_m", "m", "x"},
      {"z_m", "m", "z"},
      {"vx_mps", "m/s", "V_x"},
      {"vz_mps", "m/s", "V_z"},
      {"theta_rad", "rad", "θ"},
      {"q_radps", "rad/s", "q"},
      {"vx_err_int_m", "m", "V_xEI"},
      {"theta_err_int_rad_s", "rad s", "θ_EI"},
      {"vzc_int_m", "m", "V_zcI"},
  }};
  return kInfo[static_cast<std::size_t>(v)];
}

const VariableInfo& Info(Control c) {
  static constexpr std::array<VariableInfo, 2> kInfo{{
      {"de_cm", "cm", "δe"},
      {"dc_cm", "cm", "δc"},
  }};
  return kInfo[static_cast<std::size_t>(c)];
}

FullState Pack(const plant::Kinematics& k, const fcs::FcsState& f) {
  return {k.x_m,       k.z_m,     k.vx_mps,       k.vz_mps,
          k.theta_rad, k.q_radps, f.vx_err_int_m, f.theta_err_int_rad_s,
          f.vzc_int_m};
}

void Unpack(const FullState& s, plant::Kinematics& k, fcs::FcsState& f) {
  k = {s[0], s[1], s[2], s[3], s[4], s[5]};
  f = {s[6], s[7], s[8]};
}

}  // namespace vtol::analysis
