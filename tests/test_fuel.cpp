// Fuel burn, eq. (26): the mass lost equals the integral of the fuel-flow table along the
// flown path.
#include <gtest/gtest.h>

#include "helpers.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

double IntegrateFuelFlow(const std::vector<sim::LogRow>& log) {
  double kg = 0;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const double f0 =
        Model().trim.Lookup(log[i - 1].vx_air_mps, log[i - 1].vz_air_mps).trim.fuel_flow_kgps;
    const double f1 = Model().trim.Lookup(log[i].vx_air_mps, log[i].vz_air_mps).trim.fuel_flow_kgps;
    kg += 0.5 * (f0 + f1) * (log[i].t_s - log[i - 1].t_s);  // trapezoid
  }
  return kg;
}

class FuelBurn : public testing::TestWithParam<const char*> {};

TEST_P(FuelBurn, EqualsTheIntegralOfTheTableAlongThePath) {
  const sim::RunResult r = sim::RunScene(Model(), LoadSceneNamed(GetParam()));
  ASSERT_EQ(r.status, sim::RunStatus::kReachedStop);
  const double integral = IntegrateFuelFlow(r.log);
  EXPECT_GT(r.fuel_burned_kg, 1.0);
  EXPECT_NEAR(r.fuel_burned_kg, integral, 1e-3 * integral);
  EXPECT_NEAR(r.log.front().mass_kg - r.log.back().mass_kg, r.fuel_burned_kg, 1e-9);
}

// Level, descending and transition flight; a wind shear (fuel flow at the air speed);
// and a heavy start (the flow does not depend on mass).
INSTANTIATE_TEST_SUITE_P(Runs, FuelBurn,
                         testing::Values("run10-nominal.toml", "run21-shear_tail.toml",
                                         "run25-heavy10.toml", "run24-updraft5.toml"));

}  // namespace
}  // namespace vtol::test
