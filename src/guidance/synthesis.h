// Quadratic synthesis of the guidance gains, TR-64 eqs. (4)-(19): the Riccati equation (14)
// integrated backward in range from S(x_f) = S_f along the nominal trajectory, and the
// gains of eqs. (18)-(19). And its time-indexed counterpart for the terminal phases, where
// V_x -> 0 and range no longer serves as the independent variable.
#pragma once

#include <filesystem>
#include <vector>

#include "guidance/nominal_trajectory.h"
#include "guidance/schedule.h"

namespace vtol::guidance {

// The weighting parameters of eqs. (9)-(11) (Table 2).
struct SynthesisWeights {
  double dz_f_m = 1.0;      // terminal altitude error scale, S_f = dz_f^-2
  double dz_0_m = 1e10;     // en-route altitude error scale (~infinite: not penalised)
  double dvxc_0_mps = 0.1;  // control deviation scales
  double dvzc_0_mps = 0.1;
};

// Loads tables/table2_weights.csv; throws InputError on a defect or a non-positive value.
SynthesisWeights LoadTable2(const std::filesystem::path& path);

struct RangeGainSample {
  double x_m = 0;
  double s = 0;  // S(x) of eq. (14), 1/m^2 times (x_f - x_i) scaling as eq. (8) defines it
  double cvx_per_s = 0, cvz_per_s = 0;
};

// Eq. (14) integrated backward from x_f to x_i with classical RK4 on a step of dx_m,
// returning samples from x_i to x_f (increasing x). Eqs. (18)-(19) give the gains, with
// eq. (19)'s sign taken from eq. (13) (docs/MODEL.md): C_Vz > 0.
std::vector<RangeGainSample> SynthesizeRangeGains(const NominalTrajectory& nominal,
                                                  const SynthesisWeights& w, double x_i_m,
                                                  double x_f_m, double dx_m);

// The range-indexed guidance schedule (z_n, V_xcn, V_zcn, C_Vx, C_Vz) built from the
// nominal and the synthesized gains, in place of Table 3.
GuidanceSchedule MakeSynthesizedSchedule(const NominalTrajectory& nominal,
                                         const std::vector<RangeGainSample>& gains);

// Time-indexed synthesis for one axis of the terminal phases: d(dp)/dt = du with
// J = 1/2 S_f dp(t_f)^2 + 1/2 Int (A dp^2 + B du^2) dt, A = 1/(T dp_0^2),
// B = 1/(T du_0^2), S_f = dp_f^-2 (dp_f <= 0 means no terminal weight). dS/dt = S^2/B - A
// backward from t_f; the gain is C = S/B.
struct AxisWeights {
  double dp_0_m = 1;
  double du_0_mps = 0.5;
  double dp_f_m = 0;  // 0: no terminal weight
};

struct TimeGainSample {
  double t_s = 0;  // time from the start of the terminal phases
  double cx_per_s = 0, cz_per_s = 0;
};

std::vector<TimeGainSample> SynthesizeTimeGains(const AxisWeights& x, const AxisWeights& z,
                                                double duration_s, double dt_s);

}  // namespace vtol::guidance
