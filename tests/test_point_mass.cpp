// The point-mass models of eqs. (1)-(3) flying the same guidance, and their comparison
// with the rigid body.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "helpers.h"
#include "plant/point_mass.h"
#include "sim/compare.h"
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

TEST(PointMass, RigidBodyAndPointMassAgreeWithinAMetreOnTheNominal) {
  const sim::RunResult rigid =
      sim::RunScene(Model(), WithModel("run10-nominal.toml", plant::PlantModel::kRigid));
  const sim::RunResult point =
      sim::RunScene(Model(), WithModel("run10-nominal.toml", plant::PlantModel::kPointMass));
  const auto c = sim::CompareAlongRange({&rigid.log, &point.log}, 5.0);
  ASSERT_GT(c.x_m.size(), 500u);
  const auto worst = sim::MaxDifferences(c);
  EXPECT_LT(worst[1].h_m, 1.0);
  EXPECT_GT(worst[1].h_m, 0.0) << "the models are different; identical logs prove nothing";
}

TEST(PointMass, WindDoesNotMoveAPerfectAutopilot) {
  // Eqs. (1)-(2) have no wind in them: the point mass flies the commanded inertial velocity.
  const sim::RunResult calm =
      sim::RunScene(Model(), WithModel("run10-nominal.toml", plant::PlantModel::kPointMass));
  const sim::RunResult gusty =
      sim::RunScene(Model(), WithModel("run24-updraft5.toml", plant::PlantModel::kPointMass));
  EXPECT_NEAR(gusty.terminal.errors.dh_m, calm.terminal.errors.dh_m, 1e-12);
}

TEST(RangeComparison, InterpolatesLogsAtCommonRanges) {
  std::vector<sim::LogRow> log(2);
  log[0].x_m = 0;
  log[0].h_m = 100;
  log[1].x_m = 10;
  log[1].h_m = 90;
  sim::StateAtRange s;
  ASSERT_TRUE(sim::InterpolateAtRange(log, 2.5, &s));
  EXPECT_DOUBLE_EQ(s.h_m, 97.5);
  EXPECT_FALSE(sim::InterpolateAtRange(log, 11, &s));
}

TEST(Cli, CompareWritesEveryModelAndTheDifferences) {
  TempDir tmp;
  const auto out = tmp.path() / "cmp";
  const auto r = RunVtolsim("compare " + (DataDir() / "scenes/run11-high50.toml").string() +
                            " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* m : {"rigid", "point-mass", "point-mass-lag"}) {
    EXPECT_TRUE(std::filesystem::exists(out / m / "log.csv")) << m;
  }
  const std::string csv = ReadFile(out / "compare.csv");
  EXPECT_EQ(csv.substr(0, csv.find(',')), "x_m");
  EXPECT_NE(csv.find("dh_point_mass_m"), std::string::npos);
  const auto j = nlohmann::json::parse(ReadFile(out / "compare.json"));
  ASSERT_EQ(j["models"].size(), 3u);
  EXPECT_EQ(j["models"][1]["model"], "point-mass");
  EXPECT_LT(j["models"][1]["max_difference_from_rigid"]["h_m"].get<double>(), 5.0);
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
