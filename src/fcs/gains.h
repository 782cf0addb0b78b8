// Gains of the NASA/ERC velocity-command flight control system (TR-64 Figure 4).
#pragma once

namespace vtol::fcs {

struct FcsGains {
  double k_vx_rad_s_per_m = 0;    // K_Vx: pitch command per downrange-velocity error
  double k_ivx_per_s = 0;         // K_IVx: integral gain of the V_x loop
  double t_q_s = 0;               // T_Q: pitch-rate damping time constant
  double k_theta_cm_per_rad = 0;  // K_theta: longitudinal stick per pitch error
  double k_itheta_per_s = 0;      // K_Itheta: integral gain of the pitch loop
  double k_vz_cm_s_per_m = 0;     // K_Vz: collective per vertical-velocity error
  double k_z_per_s = 0;           // K_Z (written K_IVz in eq. 32): integral gain of the V_z loop
};

}  // namespace vtol::fcs
