// Tables: spot values against the report as printed (source units), the SI conversion of
// Table B-V, and interpolation at, between and beyond the breakpoints.
#include <gtest/gtest.h>

#include <cmath>

#include "base/csv.h"
#include "base/units.h"
#include "helpers.h"
#include "tables/breakpoints.h"

namespace vtol::test {
namespace {

using base::CsvFile;

CsvFile ReadCsv(const std::filesystem::path& path) {
  return base::ReadCsv(path, "table file");
}

// The printed value in `column` of the row whose first field is `key`.
double Printed(const CsvFile& csv, const std::string& key, std::size_t column,
               std::size_t key_col = 0) {
  for (const auto& row : csv.rows) {
    if (row.fields[key_col] == key) return base::ParseNumber(csv, row, column);
  }
  ADD_FAILURE() << "no row " << key << " in " << csv.path;
  return NAN;
}

TEST(TablesAsPrinted, TrimTablesHoldTheReportsNumbers) {
  const auto b2 = ReadCsv(DataDir() / "tables/table_b2_rod_0fpm.csv");
  const auto b3 = ReadCsv(DataDir() / "tables/table_b3_rod_1500fpm.csv");
  const auto b4 = ReadCsv(DataDir() / "tables/table_b4_rod_minus1500fpm.csv");
  // Columns: 2 theta_o, 3 de_o, 4 dc_o, 5 f, 6.. X, 11.. Z, 16.. M (u, w, q, de, dc).
  EXPECT_EQ(Printed(b2, "0", 2, 1), 9.30627);
  EXPECT_EQ(Printed(b2, "40", 4, 1), 3.73135);
  EXPECT_EQ(Printed(b2, "140", 5, 1), 1230.747);
  EXPECT_EQ(Printed(b2, "60", 8, 1), .84957);       // Xq/m
  EXPECT_EQ(Printed(b2, "100", 15, 1), -10.26600);  // Zdc/m
  EXPECT_EQ(Printed(b2, "20", 17, 1), .00978);      // Mw/Iyy
  EXPECT_EQ(Printed(b3, "40", 4, 1), 1.25071);
  EXPECT_EQ(Printed(b3, "20", 13, 1), .30060);   // Zq/m, positive as printed
  EXPECT_EQ(Printed(b3, "140", 20, 1), .08400);  // Mdc/Iyy
  EXPECT_EQ(Printed(b4, "0", 15, 1), -7.5865);   // printed with 4 decimals
  EXPECT_EQ(Printed(b4, "80", 18, 1), -1.4243);
  EXPECT_EQ(Printed(b4, "140", 2, 1), -7.20897);
  EXPECT_EQ(Printed(b4, "40", 0, 1), -1500);
}

TEST(TablesAsPrinted, VehicleGainsWeightsAndStoredGuidance) {
  // Table B-I and Figure 4 as the vehicle file holds them (SI, as the report prints them).
  const sim::SimModel& m = Model();
  EXPECT_EQ(m.vehicle.mass_kg, 6078);
  EXPECT_EQ(m.vehicle.reference_mass_kg, 6078);
  EXPECT_EQ(m.vehicle.iyy_kgm2, 102898);
  EXPECT_EQ(m.vehicle.dc_max_cm, 32.512);
  EXPECT_EQ(m.vehicle.de_min_cm, -13.97);
  EXPECT_EQ(m.gains.k_vx_rad_s_per_m, -0.03281);
  EXPECT_EQ(m.gains.k_vz_cm_s_per_m, -3.3335);
  EXPECT_EQ(m.gains.k_theta_cm_per_rad, 50.8);
  EXPECT_EQ(m.gains.t_q_s, 0.5);
  const auto t2 = ReadCsv(DataDir() / "tables/table2_weights.csv");
  EXPECT_EQ(Printed(t2, "dz_0", 1), 1e10);
  EXPECT_EQ(Printed(t2, "dVzc_0", 1), 0.1);
  const auto t3 = ReadCsv(DataDir() / "tables/table3_stored_guidance.csv");
  EXPECT_EQ(Printed(t3, "-2600", 1), -230);
  EXPECT_EQ(Printed(t3, "-2600", 4), -0.00123);
  EXPECT_EQ(Printed(t3, "-700", 5), 0.18);
  EXPECT_EQ(Printed(t3, "-600", 3), 2.5);
}

TEST(TablesLoaded, ConvertedToSiWithTableBVFactors) {
  const tables::TrimTable& t = Model().trim;
  ASSERT_EQ(t.speeds_mps().size(), 8u);
  ASSERT_EQ(t.descent_rates_mps().size(), 3u);
  EXPECT_DOUBLE_EQ(t.speeds_mps()[2], 40 * 0.51444);
  EXPECT_DOUBLE_EQ(t.descent_rates_mps()[0], -1500 * 0.005080);  // climbing first
  const tables::TrimPoint& level40 = t.At(2, 1);
  EXPECT_DOUBLE_EQ(level40.theta_o_rad, 6.62235 * M_PI / 180);
  EXPECT_DOUBLE_EQ(level40.dc_o_cm, 3.73135 * 2.540);
  EXPECT_DOUBLE_EQ(level40.fuel_flow_kgps, 763.341 * 0.0001260);
  EXPECT_DOUBLE_EQ(level40.x_per_m.u, -.02156);                      // 1/s either way
  EXPECT_DOUBLE_EQ(level40.x_per_m.q, .87508 * 0.30480);             // m/s^2 per rad/s
  EXPECT_DOUBLE_EQ(level40.z_per_m.dc, -7.65410 * 0.30480 / 2.540);  // m/s^2 per cm
  EXPECT_DOUBLE_EQ(level40.m_per_iyy.u, -.00587 * 3.2808);           // rad/s^2 per m/s
  EXPECT_DOUBLE_EQ(level40.m_per_iyy.de, .40144 / 2.540);            // rad/s^2 per cm
  const tables::TrimPoint& descending0 = t.At(0, 2);                 // B-III, 0 kts
  EXPECT_DOUBLE_EQ(descending0.de_o_cm, .03060 * 2.540);
  const sim::SimModel& m = Model();
  EXPECT_EQ(m.vehicle.mass_kg, 6078);
  EXPECT_EQ(m.limits.dc_max_cm, 32.512);
  EXPECT_EQ(m.gains.k_z_per_s, 1.6);
}

TEST(TrimLookup, AtBreakpointsReturnsTheStoredPoint) {
  const tables::TrimTable& t = Model().trim;
  for (std::size_t i = 0; i < t.speeds_mps().size(); ++i) {
    for (std::size_t j = 0; j < t.descent_rates_mps().size(); ++j) {
      const auto r = t.Lookup(t.speeds_mps()[i], t.descent_rates_mps()[j]);
      EXPECT_FALSE(r.outside);
      EXPECT_DOUBLE_EQ(r.trim.theta_o_rad, t.At(i, j).theta_o_rad) << i << "," << j;
      EXPECT_DOUBLE_EQ(r.trim.m_per_iyy.dc, t.At(i, j).m_per_iyy.dc) << i << "," << j;
    }
  }
}

TEST(TrimLookup, BetweenBreakpointsIsBilinear) {
  const tables::TrimTable& t = Model().trim;
  const double v40 = t.speeds_mps()[2], v60 = t.speeds_mps()[3];
  const double level = 0, descending = t.descent_rates_mps()[2];
  // Halfway in speed at 0 ft/min: the mean of the two printed values.
  auto mid = t.Lookup(0.5 * (v40 + v60), level);
  EXPECT_NEAR(mid.trim.dc_o_cm, 0.5 * (3.73135 + 3.51111) * 2.54, 1e-12);
  // Halfway in rate of descent at 40 kts (750 ft/min).
  auto half_rod = t.Lookup(v40, 0.5 * descending);
  EXPECT_NEAR(half_rod.trim.dc_o_cm, 0.5 * (3.73135 + 1.25071) * 2.54, 1e-12);
  // A quarter of the way in both: bilinear weights of the four corners.
  auto q = t.Lookup(v40 + 0.25 * (v60 - v40), 0.25 * descending);
  const double expect_deg =
      0.75 * 0.75 * 6.62235 + 0.25 * 0.75 * 4.75227 + 0.75 * 0.25 * 6.99471 + 0.25 * 0.25 * 5.34340;
  EXPECT_NEAR(q.trim.theta_o_rad * 180 / M_PI, expect_deg, 1e-9);
  EXPECT_FALSE(q.outside);
}

TEST(TrimLookup, BeyondTheGridClampsAndSaysSo) {
  const tables::TrimTable& t = Model().trim;
  const auto fast = t.Lookup(200.0, 0);
  EXPECT_TRUE(fast.outside);
  EXPECT_DOUBLE_EQ(fast.trim.theta_o_rad, t.At(7, 1).theta_o_rad);
  const auto backwards = t.Lookup(-3.0, 0);
  EXPECT_TRUE(backwards.outside);
  EXPECT_DOUBLE_EQ(backwards.trim.dc_o_cm, 5.01959 * 2.54);
  const auto steep = t.Lookup(t.speeds_mps()[2], 20.0);  // 3900 ft/min descent
  EXPECT_TRUE(steep.outside);
  EXPECT_DOUBLE_EQ(steep.trim.dc_o_cm, 1.25071 * 2.54);
}

TEST(StoredGuidance, InterpolatesInRangeAndClampsOutside) {
  const guidance::GuidanceSchedule& s = Model().schedule;
  ASSERT_EQ(s.points().size(), 7u);
  const auto mid = s.At(-800);  // halfway between -900 and -700
  EXPECT_DOUBLE_EQ(mid.zn_m, -50);
  EXPECT_DOUBLE_EQ(mid.cvz_per_s, 0.12);
  EXPECT_DOUBLE_EQ(mid.cvx_per_s, -0.012);
  const auto transition = s.At(-2800);  // halfway through the level-to-glide transition
  EXPECT_DOUBLE_EQ(transition.vzcn_mps, 1.25);
  EXPECT_DOUBLE_EQ(s.At(-600).cvz_per_s, 0.6);
  EXPECT_DOUBLE_EQ(s.At(-5000).zn_m, -250);
  EXPECT_DOUBLE_EQ(s.At(-100).cvx_per_s, -0.06);
}

TEST(Breakpoints, BinarySearchBracketsAndClamps) {
  const std::vector<double> b = {0, 10, 20, 40};
  auto at = tables::FindBracket(b, 20);
  EXPECT_EQ(at.lower, 2u);
  EXPECT_DOUBLE_EQ(at.fraction, 0);
  auto between = tables::FindBracket(b, 30);
  EXPECT_EQ(between.lower, 2u);
  EXPECT_DOUBLE_EQ(between.fraction, 0.5);
  auto last = tables::FindBracket(b, 40);
  EXPECT_EQ(last.lower, 2u);
  EXPECT_DOUBLE_EQ(last.fraction, 1);
  EXPECT_FALSE(last.clamped);
  auto below = tables::FindBracket(b, -1);
  EXPECT_TRUE(below.clamped);
  EXPECT_EQ(below.lower, 0u);
  EXPECT_DOUBLE_EQ(below.fraction, 0);
  auto above = tables::FindBracket(b, 41);
  EXPECT_TRUE(above.clamped);
  EXPECT_DOUBLE_EQ(above.fraction, 1);
  const std::vector<double> one = {5};
  EXPECT_FALSE(tables::FindBracket(one, 5).clamped);
  EXPECT_TRUE(tables::FindBracket(one, 6).clamped);
}

}  // namespace
}  // namespace vtol::test
