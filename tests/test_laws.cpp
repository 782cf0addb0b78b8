// The pure control, guidance and aerodynamic laws, checked against their equations.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/near_trim.h"
#include "fcs/control_law.h"
#include "guidance/schedule.h"
#include "helpers.h"

namespace vtol::test {
namespace {

const tables::TrimPoint& Level40() {
  return Model().trim.At(2, 1);
}

fcs::FcsInput AtTrim(double v_mps, double theta_rad, double z_m) {
  return {v_mps, 0, v_mps, 0, theta_rad, 0, z_m};
}

TEST(Fcs, TrimIntegratorsHoldTheTrimControls) {  // eqs. (33)-(35)
  const auto& m = Model();
  const auto& trim = Level40();
  const double z_m = -250, v = 40 * 0.51444;
  const fcs::FcsState s = fcs::TrimFcsState(m.gains, trim, z_m);
  const fcs::FcsOutput out =
      fcs::EvaluateFcs(m.gains, m.limits, s, AtTrim(v, trim.theta_o_rad, z_m));
  EXPECT_NEAR(out.de_cm, trim.de_o_cm, 1e-12);
  EXPECT_NEAR(out.dc_cm, trim.dc_o_cm, 1e-12);
  EXPECT_NEAR(out.theta_error_rad, 0, 1e-15);
  EXPECT_EQ(out.rate.vx_err_int_m, 0);
  EXPECT_EQ(out.rate.vzc_int_m, 0);
}

TEST(Fcs, ErrorsDriveTheControlsTheRightWay) {
  const auto& m = Model();
  const auto& trim = Level40();
  const double v = 20;
  const fcs::FcsState s = fcs::TrimFcsState(m.gains, trim, -250);
  const auto base = fcs::EvaluateFcs(m.gains, m.limits, s, AtTrim(v, trim.theta_o_rad, -250));
  fcs::FcsInput slow = AtTrim(v, trim.theta_o_rad, -250);
  slow.vxc_mps = v + 1;  // too slow: pitch the nose down (eq. 30 with K_Vx < 0)
  const auto o1 = fcs::EvaluateFcs(m.gains, m.limits, s, slow);
  EXPECT_LT(o1.theta_error_rad, 0);
  EXPECT_NEAR(o1.de_cm - base.de_cm, m.gains.k_theta_cm_per_rad * m.gains.k_vx_rad_s_per_m, 1e-12);
  fcs::FcsInput sinking_slowly = AtTrim(v, trim.theta_o_rad, -250);
  sinking_slowly.vzc_mps = 1;  // asked to descend: lower the collective (eq. 32, K_Vz < 0)
  const auto o2 = fcs::EvaluateFcs(m.gains, m.limits, s, sinking_slowly);
  EXPECT_NEAR(o2.dc_cm - base.dc_cm, m.gains.k_vz_cm_s_per_m, 1e-12);
  fcs::FcsInput pitching_up = AtTrim(v, trim.theta_o_rad, -250);
  pitching_up.q_radps = 0.1;  // rate damping T_Q
  const auto o3 = fcs::EvaluateFcs(m.gains, m.limits, s, pitching_up);
  EXPECT_NEAR(o3.theta_error_rad, -m.gains.t_q_s * 0.1, 1e-15);
}

TEST(Fcs, ControlsSaturateAtTableB1LimitsButIntegratorsKeepIntegrating) {
  const auto& m = Model();
  const auto& trim = Level40();
  const fcs::FcsState s = fcs::TrimFcsState(m.gains, trim, -250);
  fcs::FcsInput in = AtTrim(20, trim.theta_o_rad, -250);
  in.vzc_mps = 10;  // a 10 m/s descent command: 33 cm of collective down, past 0
  const auto out = fcs::EvaluateFcs(m.gains, m.limits, s, in);
  EXPECT_EQ(out.dc_cm, 0);
  EXPECT_LT(out.dc_unsaturated_cm, 0);
  EXPECT_EQ(out.rate.vzc_int_m, 10);
  in = AtTrim(20, trim.theta_o_rad - 1.0, -250);  // 1 rad nose-down: stick fully aft
  EXPECT_EQ(fcs::EvaluateFcs(m.gains, m.limits, s, in).de_cm, 13.97);
}

TEST(Guidance, Eqs16And17FunnelTowardTheNominal) {
  const guidance::GuidancePoint p{-900, -60, 25, 2.5, -0.006, 0.06};
  const auto on = guidance::ComputeVelocityCommand(p, -60);
  EXPECT_EQ(on.vxc_mps, 25);
  EXPECT_EQ(on.vzc_mps, 2.5);
  const auto high = guidance::ComputeVelocityCommand(p, -70);  // 10 m too high
  EXPECT_DOUBLE_EQ(high.vzc_mps, 2.5 + 0.6);                   // descend faster
  EXPECT_DOUBLE_EQ(high.vxc_mps, 25 - 0.06);                   // and slow down
}

TEST(NearTrim, InTrimTheAeroForceCancelsTheWeight) {
  const auto& m = Model();
  const auto& table = m.trim;
  const double v = table.speeds_mps()[3];  // 60 kts, 1500 ft/min descent
  const double vz = table.descent_rates_mps()[2];
  const auto trim = table.Lookup(v, vz).trim;
  const double mass = 5000;  // the trim force balances whatever the weight is
  const auto loads = aero::ComputeNearTrimLoads(
      table, m.aero_constants,
      {{v, vz}, {v, vz}, trim.theta_o_rad, 0, trim.de_o_cm, trim.dc_o_cm, mass});
  const double g = m.aero_constants.gravity_mps2;
  // Gravity on body axes is (-m g sin theta, m g cos theta).
  EXPECT_NEAR(loads.force_N.x - mass * g * std::sin(trim.theta_o_rad), 0, 1e-9);
  EXPECT_NEAR(loads.force_N.z + mass * g * std::cos(trim.theta_o_rad), 0, 1e-9);
  EXPECT_NEAR(loads.moment_Nm, 0, 1e-9);
  EXPECT_NEAR(loads.dv_body_mps.x, 0, 1e-12);
  EXPECT_NEAR(loads.dv_body_mps.z, 0, 1e-12);
  // Body axes: nose-up pitch in level flight gives W > 0 (air from below).
  EXPECT_GT(loads.v_body_air_mps.z, 0);
}

TEST(NearTrim, PerturbationsUseTheDerivativesTimesTheReferenceMass) {
  const auto& m = Model();
  const auto& trim = Level40();
  const double v = m.trim.speeds_mps()[2];
  const double m_ref = m.aero_constants.reference_mass_kg;
  const aero::NearTrimInput base{{v, 0},       {v, 0}, trim.theta_o_rad, 0, trim.de_o_cm,
                                 trim.dc_o_cm, m_ref};
  aero::NearTrimInput in = base;
  in.q_radps = 0.05;
  in.dc_cm += 1;
  const auto a = aero::ComputeNearTrimLoads(m.trim, m.aero_constants, base);
  const auto b = aero::ComputeNearTrimLoads(m.trim, m.aero_constants, in);
  EXPECT_NEAR(b.force_N.z - a.force_N.z, m_ref * (trim.z_per_m.q * 0.05 + trim.z_per_m.dc), 1e-6);
  EXPECT_NEAR(b.moment_Nm - a.moment_Nm,
              m.vehicle.iyy_kgm2 * (trim.m_per_iyy.q * 0.05 + trim.m_per_iyy.dc), 1e-6);
}

TEST(NearTrim, InertialTrimVelocityCountsTheWindInDeltaU) {
  const auto& m = Model();
  const double v_air = m.trim.speeds_mps()[2];
  const auto trim = m.trim.Lookup(v_air, 0).trim;
  // A 5 m/s headwind: inertial 5 m/s slower than the air-relative speed.
  const aero::NearTrimInput literal{
      {v_air, 0}, {v_air - 5, 0}, trim.theta_o_rad, 0, trim.de_o_cm, trim.dc_o_cm, 6078};
  const auto loads = aero::ComputeNearTrimLoads(m.trim, m.aero_constants, literal);
  EXPECT_NEAR(loads.dv_body_mps.x, 5 * std::cos(trim.theta_o_rad), 1e-12);
  EXPECT_NEAR(loads.dv_body_mps.z, 5 * std::sin(trim.theta_o_rad), 1e-12);
}

}  // namespace
}  // namespace vtol::test
