// The trim force of eqs. (20)-(21) is Table B-I's reference weight (the tables were
// computed at 13,400 lb): a heavier aircraft must find the extra lift with more collective.
// The current-mass reading trims any weight for free.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

// The collective after 15 s of the level cruise at 25 m/s that starts the approach.
double LevelCollective(double mass_factor, aero::TrimForceMass trim_force_mass) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.initial.mass_factor = mass_factor;
  scene.aero.trim_force_mass = trim_force_mass;
  sim::Simulation s(Model(), scene);
  while (s.state().t_s < 15 - 1e-9) EXPECT_TRUE(s.Step());
  return s.signals().controls.dc_cm;
}

TEST(TrimForce, AHeavierAircraftNeedsMoreCollective) {
  const double nominal = LevelCollective(1.0, aero::TrimForceMass::kReference);
  const double heavy = LevelCollective(1.1, aero::TrimForceMass::kReference);
  const double light = LevelCollective(0.9, aero::TrimForceMass::kReference);
  EXPECT_GT(heavy, nominal);
  EXPECT_LT(light, nominal);
  // Closed form, to first order: 10 % more weight at the trim attitude is balanced by the
  // collective alone through Z_dc (Tables B-II..B-IV, per unit mass): g cos(theta_o) 0.1 /
  // -Z_dc, less what the pitch and speed perturbations take (the check allows 25 %).
  const auto trim = Model().trim.Lookup(25, 0).trim;
  const double expected_cm =
      0.1 * Model().aero_constants.gravity_mps2 * std::cos(trim.theta_o_rad) / -trim.z_per_m.dc;
  EXPECT_NEAR(heavy - nominal, expected_cm, 0.25 * expected_cm);
  EXPECT_NEAR(nominal - light, expected_cm, 0.25 * expected_cm);
}

TEST(TrimForce, WithTheCurrentMassAnyWeightIsTrimmedForFree) {
  const double nominal = LevelCollective(1.0, aero::TrimForceMass::kCurrent);
  const double heavy = LevelCollective(1.1, aero::TrimForceMass::kCurrent);
  EXPECT_NEAR(heavy, nominal, 1e-3);
}

TEST(TrimForce, MassesTheTablesCannotRepresentAreWarnedOf) {
  sim::SceneDef scene = LoadSceneNamed("run25-heavy10.toml");  // M_i = +10 %: no warning
  EXPECT_TRUE(sim::RunScene(Model(), scene).warnings.empty());
  scene.initial.mass_factor = 1.3;
  const auto warnings = sim::RunScene(Model(), scene).warnings;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1.30 times the mass the trim tables"), std::string::npos)
      << warnings[0];
}

}  // namespace
}  // namespace vtol::test
