// The Appendix A analytic model: Table A-I reproduced, the trim a true equilibrium, the
// forces behaving physically, the constants consistent with Table B-I, and clean failure
// where no trim exists.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aero/analytic.h"
#include "aero/analytic_table_a1.h"
#include "aero/analytic_tables.h"
#include "aero/analytic_trim.h"
#include "helpers.h"

namespace vtol::test {
namespace {

using aero::AnalyticConstants;
using aero::AnalyticTrimStatus;
using aero::AnalyticVariant;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string Row(const aero::TableA1Row& r) {
  return std::to_string(static_cast<int>(r.v_horizontal_kts)) + " kts, " +
         std::to_string(static_cast<int>(r.climb_fpm)) + " ft/min";
}

// Acceptance (issue 4): every delta_c within 0.8 in and alpha within 1.2 deg of the
// report's column (2). docs/APPENDIX_A.md explains what is left.
TEST(AnalyticTrim, ReproducesTableA1ColumnTwo) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  for (const aero::TableA1Row& r : aero::kTableA1) {
    const aero::AnalyticTrim t = aero::SolveAnalyticTrim(k, v, r.v_horizontal_kts, r.climb_fpm);
    ASSERT_TRUE(t.ok()) << Row(r) << ": " << t.reason;
    EXPECT_NEAR(t.dc_in, r.dc_report_in, 0.8) << Row(r);
    EXPECT_NEAR(t.alpha_rad * kDegPerRad, r.alpha_report_deg, 1.2) << Row(r);
  }
}

// The tables' trim, expressed as Table A-I expresses it, is Vertol's column (1).
TEST(AnalyticTrim, TablesGiveVertolsColumnOne) {
  for (const aero::TableA1Row& r : aero::kTableA1) {
    const aero::TableTrimInReportUnits t =
        aero::LookupTableTrim(Model().trim, r.v_horizontal_kts, r.climb_fpm);
    EXPECT_FALSE(t.outside) << Row(r);
    EXPECT_NEAR(t.dc_in, r.dc_vertol_in, 0.006) << Row(r);
    EXPECT_NEAR(t.alpha_deg, r.alpha_vertol_deg, 0.15) << Row(r);
  }
}

// At the solution the four forces of Figure A-1 and the weight sum to zero, checked in
// earth axes independently of how eqs. resolve them.
TEST(AnalyticTrim, ForcesBalanceInEarthAxes) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  for (const aero::TableA1Row& r : aero::kTableA1) {
    const aero::AnalyticTrim t = aero::SolveAnalyticTrim(k, v, r.v_horizontal_kts, r.climb_fpm);
    ASSERT_TRUE(t.ok()) << Row(r);
    const aero::AnalyticForces f =
        aero::ComputeAnalyticForces(k, v, t.v_fps, t.alpha_nfp_rad, t.dc_in);
    const double nfp = t.gamma_rad + t.alpha_nfp_rad;  // NFP attitude above the horizon
    const double fx = -f.thrust_lb * std::sin(nfp) - f.h_lb * std::cos(nfp) -
                      f.parasite_lb * std::cos(t.gamma_rad);
    const double fz = f.thrust_lb * std::cos(nfp) - f.h_lb * std::sin(nfp) -
                      f.parasite_lb * std::sin(t.gamma_rad) - k.weight_lb;
    EXPECT_NEAR(fx, 0.0, 1e-6) << Row(r) << " [lb]";
    EXPECT_NEAR(fz, 0.0, 1e-6) << Row(r) << " [lb]";
    EXPECT_NEAR(t.theta_rad, t.alpha_rad + t.gamma_rad, 1e-15);
    EXPECT_EQ(f.inflow_roots, 1) << Row(r);
  }
}

TEST(AnalyticForces, MoreCollectiveGivesMoreThrust) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  for (double kts : {0.0, 40.0, 80.0, 120.0}) {
    for (double alpha_nfp_deg : {-10.0, 0.0, 10.0}) {
      double last_lb = -1e9;
      for (double dc_in = 0; dc_in <= 12.8; dc_in += 0.8) {
        const aero::AnalyticForces f = aero::ComputeAnalyticForces(
            k, v, kts * aero::kFpsPerKnot, alpha_nfp_deg * kRadPerDeg, dc_in);
        ASSERT_TRUE(f.valid);
        EXPECT_GT(f.thrust_lb, last_lb) << kts << " kts, dc " << dc_in;
        last_lb = f.thrust_lb;
      }
    }
  }
}

// In hover (mu = 0) eq. A-10 is momentum theory, lambda = sqrt(C_T / 2); there is no H
// force, so the trim holds the NFP level: alpha = alpha_0, near the tables' theta_o of 9.3.
TEST(AnalyticForces, HoverIsMomentumTheory) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  const aero::AnalyticTrim t = aero::SolveAnalyticTrim(k, v, 0, 0);
  ASSERT_TRUE(t.ok()) << t.reason;
  EXPECT_NEAR(t.forces.lambda, std::sqrt(t.forces.ct / 2), 1e-12);
  EXPECT_NEAR(t.forces.h_lb, 0.0, 1e-9);
  EXPECT_NEAR(t.forces.thrust_lb, k.weight_lb, 1e-6);
  EXPECT_NEAR(t.alpha_rad * kDegPerRad, 9.0, 1e-6);
  EXPECT_NEAR(t.dc_in, Model().trim.At(0, 1).dc_o_cm / 2.54, 0.35);  // 4.73 vs 5.02 in
}

// approximate A-10 for mu >= 0.1 and small angles; they are undefined in hover.
TEST(AnalyticForces, ApproximateInflowTracksExactAboveMuOfATenth) {
  const AnalyticConstants k;
  AnalyticVariant exact, approx;
  approx.inflow = aero::InflowModel::kApprox;
  for (double kts : {60.0, 80.0, 100.0, 120.0}) {
    for (double alpha_nfp_deg : {-10.0, -5.0, 0.0, 5.0}) {
      const double v_fps = kts * aero::kFpsPerKnot, a = alpha_nfp_deg * kRadPerDeg;
      const aero::AnalyticForces fe = aero::ComputeAnalyticForces(k, exact, v_fps, a, 4.0);
      const aero::AnalyticForces fa = aero::ComputeAnalyticForces(k, approx, v_fps, a, 4.0);
      EXPECT_NEAR(fa.ct, fe.ct, 0.03 * fe.ct + 1e-5) << kts << " kts, " << alpha_nfp_deg;
      EXPECT_NEAR(fa.lambda, fe.lambda, 0.004) << kts << " kts, " << alpha_nfp_deg;
    }
  }
  EXPECT_FALSE(aero::ComputeAnalyticForces(k, approx, 0.0, 0.0, 4.0).valid);
}

// alpha_0 enters only as alpha = (alpha - alpha_0) + alpha_0: switching it moves alpha by
// exactly 2.25 deg and leaves the collective alone. At 80 kts and 1500 ft/min the airspeed
// is 81.4 kts, so the choice of speed matters there.
TEST(AnalyticTrim, Alpha0SwitchMovesAlphaOnly) {
  const AnalyticConstants k;
  AnalyticVariant horizontal, airspeed;
  airspeed.alpha0_speed = aero::Alpha0Speed::kAirspeed;
  const aero::AnalyticTrim h = aero::SolveAnalyticTrim(k, horizontal, 80, -1500);
  const aero::AnalyticTrim a = aero::SolveAnalyticTrim(k, airspeed, 80, -1500);
  ASSERT_TRUE(h.ok() && a.ok());
  EXPECT_NEAR(a.dc_in, h.dc_in, 1e-9);
  EXPECT_NEAR((a.alpha_rad - h.alpha_rad) * kDegPerRad, 2.25, 1e-9);
}

// Appendix A prints S = 367 ft^2. Table B-I's 3670 ft^2 (341 m^2) is two discs of radius
// 24.17 ft, and the printed solidity follows from that radius and B-I's 1.5 ft chord with
// three blades: the 367 lost a zero.
TEST(AnalyticConstants, DiskAreaAndSolidityAgreeWithTableB1) {
  const AnalyticConstants k;
  const double area_ft2 = 341.0 / (0.30480 * 0.30480);  // Table B-I: S = 341 m^2
  EXPECT_NEAR(k.disk_area_ft2, area_ft2, 0.005 * area_ft2);
  const double radius_ft = std::sqrt(k.disk_area_ft2 / (2 * std::numbers::pi));
  const double chord_ft = 0.4572 / 0.30480;  // Table B-I: c = 0.4572 m
  EXPECT_NEAR(3 * chord_ft / (std::numbers::pi * radius_ft), k.solidity, 0.0005);
  // Blade loading C_T / sigma in level 40 kt trim: about 0.06 with 3670 ft^2 (a normal
  // rotor), ten times that, far past stall, with 367.
  const aero::AnalyticTrim t = aero::SolveAnalyticTrim(k, {}, 40, 0);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t.forces.ct / k.solidity, 0.056, 0.005);
}

TEST(AnalyticConstants, PrintedDiskAreaGivesNoTrimWithinTheTravel) {
  AnalyticConstants k;
  k.disk_area_ft2 = 367;
  for (const aero::TableA1Row& r : aero::kTableA1) {
    const aero::AnalyticTrim t = aero::SolveAnalyticTrim(k, {}, r.v_horizontal_kts, r.climb_fpm);
    EXPECT_FALSE(t.ok()) << Row(r) << ": dc " << t.dc_in;
  }
}

TEST(AnalyticTrim, FailsCleanlyWhereNoTrimExists) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  // Vertical climb: the rotor would have to face the flight path (alpha - alpha_0 = -90).
  const aero::AnalyticTrim vertical = aero::SolveAnalyticTrim(k, v, 0, 1500);
  EXPECT_EQ(vertical.status, AnalyticTrimStatus::kNoTrim);
  EXPECT_FALSE(vertical.reason.empty());
  // Beyond the model's top speed (about 145 kts level) the drag outgrows the rotor.
  const aero::AnalyticTrim fast = aero::SolveAnalyticTrim(k, v, 160, 0);
  EXPECT_EQ(fast.status, AnalyticTrimStatus::kNoTrim);
  // The equations balance at 60 kts, 3000 ft/min down, but only with the stick below 0.
  const aero::AnalyticTrim steep = aero::SolveAnalyticTrim(k, v, 60, -3000);
  EXPECT_EQ(steep.status, AnalyticTrimStatus::kOutsideCollectiveTravel);
  EXPECT_LT(steep.dc_in, k.dc_min_in);
  EXPECT_NE(steep.reason.find("travel"), std::string::npos);
}

// Climbing costs collective, descending saves it; at fixed climb the familiar bucket of
// power required shows as a minimum of collective at moderate speed.
TEST(AnalyticTrim, CollectiveFollowsPowerRequired) {
  const AnalyticConstants k;
  const AnalyticVariant v;
  for (double kts : {20.0, 40.0, 60.0, 80.0, 100.0}) {
    const double down = aero::SolveAnalyticTrim(k, v, kts, -1500).dc_in;
    const double level = aero::SolveAnalyticTrim(k, v, kts, 0).dc_in;
    const double up = aero::SolveAnalyticTrim(k, v, kts, 1500).dc_in;
    EXPECT_LT(down, level) << kts;
    EXPECT_LT(level, up) << kts;
  }
  const double hover = aero::SolveAnalyticTrim(k, v, 0, 0).dc_in;
  const double cruise = aero::SolveAnalyticTrim(k, v, 60, 0).dc_in;
  const double fast = aero::SolveAnalyticTrim(k, v, 120, 0).dc_in;
  EXPECT_LT(cruise, hover);
  EXPECT_LT(cruise, fast);
}

}  // namespace
}  // namespace vtol::test
