// The point-mass models of eqs. (1)-(3) flying the same guidance (their comparison with the
// rigid body: test_compare.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "helpers.h"
#include "plant/point_mass.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

sim::SceneDef WithModel(const char* scene, plant::PlantModel m) {
  sim::SceneDef s = LoadSceneNamed(scene);
  s.sim.model = m;
  return s;
}

TEST(PointMass, VelocityIsTheCommandEachStep) {  // eqs. (1)-(2)
  plant::PointMassPlant p(0.0, Model().gear);
  plant::PlantState s = p.Start({-3500, -250, 25, 0, 0, 0});
  p.Step({{}, 0, 24, 2.5, 0.1}, 0, 0.5, s);
  const plant::Kinematics& k = s.point;
  EXPECT_EQ(k.vx_mps, 24);
  EXPECT_EQ(k.vz_mps, 2.5);
  EXPECT_DOUBLE_EQ(k.x_m, -3500 + 12);
  EXPECT_DOUBLE_EQ(k.z_m, -250 + 1.25);
  EXPECT_EQ(k.theta_rad, 0.1);
}

TEST(PointMass, LagReachesTheCommandExponentially) {
  const double tau = 1.5, dt = 0.01;
  plant::PointMassPlant p(tau, Model().gear);
  plant::PlantState s = p.Start({0, 0, 20, 0, 0, 0});
  for (int i = 0; i < 300; ++i) p.Step({{}, 0, 25, 0, 0}, 0, dt, s);  // 3 s of a 5 m/s step
  const double expected_v = 25 - 5 * std::exp(-3.0 / tau);
  EXPECT_NEAR(s.point.vx_mps, expected_v, 1e-12);
  // Position: the integral of 25 - 5 exp(-t/tau) over 3 s.
  EXPECT_NEAR(s.point.x_m, 25 * 3 - 5 * tau * (1 - std::exp(-3.0 / tau)), 1e-9);
}

TEST(PointMass, NominalRunReachesStartFlareOnTheNominal) {
  const sim::RunResult r =
      sim::RunScene(Model(), WithModel("run10-nominal.toml", plant::PlantModel::kPointMass));
  ASSERT_EQ(r.status, sim::RunStatus::kReachedStop);
  EXPECT_LT(std::abs(r.terminal.errors.dh_m), 0.01);
  EXPECT_LT(std::abs(r.terminal.errors.dvx_mps), 0.01);
  EXPECT_LT(std::abs(r.terminal.errors.dvz_mps), 0.01);
}

TEST(PointMass, WindDoesNotMoveAPerfectAutopilot) {
  // Eqs. (1)-(2) have no wind in them: the point mass flies the commanded inertial velocity.
  const sim::RunResult calm =
      sim::RunScene(Model(), WithModel("run10-nominal.toml", plant::PlantModel::kPointMass));
  const sim::RunResult gusty =
      sim::RunScene(Model(), WithModel("run24-updraft5.toml", plant::PlantModel::kPointMass));
  EXPECT_NEAR(gusty.terminal.errors.dh_m, calm.terminal.errors.dh_m, 1e-12);
}

TEST(Cli, Table4WithAPointMassModelPrintsBothSideBySide) {
  TempDir tmp;
  const auto r = RunVtolsim("table4 --model point-mass --json " + (tmp.path() / "t.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ours (rigid, table3)"), std::string::npos);
  EXPECT_NE(r.output.find("point-mass"), std::string::npos);
  const auto j = nlohmann::json::parse(ReadFile(tmp.path() / "t.json"));
  EXPECT_TRUE(j["runs"][0]["models"].contains("point-mass"));
  EXPECT_TRUE(j["runs"][0]["ours"].contains("dh_m"));
}

}  // namespace
}  // namespace vtol::test
