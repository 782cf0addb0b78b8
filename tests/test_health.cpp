// Every run tells the truth about how it ended: the health check names a diverged state,
// a ground impact or a departure from the envelope; ODE never kills the process; a
// touchdown is judged against the landing-gear rules.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"
#include "plant/rigid_body.h"
#include "sim/health.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

TEST(OdeHandlers, AnOdeAssertionThrowsInsteadOfAborting) {
  plant::RigidBodyPlant body(1e4, 1e5, 9.80665);
  plant::PlantState s = body.Start(plant::Kinematics{0, -250, 25, 0, 0, 0});
  // ODE's mass check fails an internal assertion, which by default calls abort().
  EXPECT_THROW(body.Step({}, 0, -1, 0.01, s), plant::PhysicsEngineError);
}

TEST(Health, ATinyMassEndsWithANamedStatusNotAnAbort) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.initial.mass_factor = 0.01;  // aborted inside ODE before the health check
  const sim::RunResult r = sim::RunScene(Model(), scene);
  EXPECT_FALSE(sim::Succeeded(r.status)) << sim::ToString(r.status);
  EXPECT_NE(r.reason.find(" at t = "), std::string::npos) << r.reason;
}

TEST(Health, ALightlyWeightedSynthesisRunsInsteadOfAborting) {
  sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  scene.guidance.schedule = sim::SceneDef::Guidance::Schedule::kSynthesized;
  for (double w : {1.0, 10.0, 100.0}) {  // each aborted inside ODE: eq. (14) overflowed
    scene.guidance.dvzc_0_mps = w;
    const sim::RunResult r = sim::RunScene(Model(), scene);
    EXPECT_EQ(r.status, sim::RunStatus::kReachedStop) << w << ": " << r.reason;
  }
}

TEST(Health, AStrongUpdraftEndsInANamedStatusAboveTheGround) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.wind.wz_mps = -20;  // exited 0 with the aircraft at h = -5955 m
  const sim::RunResult r = sim::RunScene(Model(), scene);
  EXPECT_FALSE(sim::Succeeded(r.status));
  EXPECT_TRUE(r.status == sim::RunStatus::kLeftEnvelope ||
              r.status == sim::RunStatus::kGroundImpact)
      << sim::ToString(r.status);
  for (const sim::LogRow& row : r.log) ASSERT_GT(row.h_m, 0) << "at t = " << row.t_s;
}

TEST(Health, AStartFlareRunThatMeetsTheRunwayIsAGroundImpact) {
  sim::HealthInput in;
  in.kin = {-1000, -1.5, 25, 2, 0, 0};  // c.g. 1.5 m up: the tyres, 2 m below it, are in
  in.mass_kg = 6078;
  in.reference_weight_N = 6078 * 9.80665;
  in.iyy_kgm2 = 1e5;
  in.v_air_mps = {25, 2};
  in.runway_is_obstacle = true;
  in.gear = &Model().gear;
  const auto f = sim::CheckHealth(in);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, sim::Fault::kGroundImpact);
  in.runway_is_obstacle = false;  // a touchdown run: the gear meets it
  EXPECT_FALSE(sim::CheckHealth(in));
}

TEST(Health, NonFiniteOrAbsurdNumbersDiverge) {
  sim::HealthInput ok;
  ok.kin = {-1000, -100, 25, 0, 0.1, 0};
  ok.mass_kg = 6078;
  ok.reference_weight_N = 6078 * 9.80665;
  ok.iyy_kgm2 = 1e5;
  ok.v_air_mps = {25, 0};
  ok.force_N = {0, -ok.reference_weight_N};
  ASSERT_FALSE(sim::CheckHealth(ok));
  auto kind = [](sim::HealthInput in) { return sim::CheckHealth(in).value().kind; };
  sim::HealthInput in = ok;
  in.kin.vz_mps = NAN;
  EXPECT_EQ(kind(in), sim::Fault::kDiverged);
  in = ok;
  in.mass_kg = 0;
  EXPECT_EQ(kind(in), sim::Fault::kDiverged);
  in = ok;
  in.force_N.z = -50 * ok.reference_weight_N;
  EXPECT_EQ(kind(in), sim::Fault::kDiverged);
  in = ok;
  in.kin.theta_rad = 1.2;  // 69 deg
  EXPECT_EQ(kind(in), sim::Fault::kLeftEnvelope);
}

TEST(Landing, LimitsFollowTheDropTestsOfPart29) {
  const sim::LandingCriteria& c = Model().landing;
  // 8 in and 12 in free drops.
  EXPECT_NEAR(c.limit_sink_mps, std::sqrt(2 * 9.80665 * 0.2032), 1e-9);
  EXPECT_NEAR(c.reserve_sink_mps, std::sqrt(2 * 9.80665 * 0.3048), 1e-9);
  // The load of a drop onto a spring-damper starts at c v (both legs); with our gear's
  // damping ratio (about 0.5) it peaks there.
  EXPECT_NEAR(c.limit_load_N, 2 * Model().gear.damping_Ns_per_m * c.limit_sink_mps,
              1e-3 * c.limit_load_N);
  EXPECT_GT(c.reserve_load_N, c.limit_load_N);
}

TEST(Landing, JudgedBySinkRateGroundSpeedPitchLoadAndTyreDepth) {
  const sim::LandingCriteria& c = Model().landing;
  const sim::ContactMeasures gentle{0.3, 0.1, 0.15, 70e3, ""};
  EXPECT_EQ(sim::JudgeLanding(gentle, c).outcome, sim::LandingOutcome::kLanded);
  EXPECT_EQ(sim::JudgeLanding(gentle, c).reason, "");
  auto outcome = [&c](sim::ContactMeasures m) { return sim::JudgeLanding(m, c).outcome; };
  sim::ContactMeasures m = gentle;
  m.sink_mps = 2.2;
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kHardLanding);
  m.sink_mps = 3.0;
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kCrashed);
  m = gentle;
  m.ground_speed_mps = 8;
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kHardLanding);
  m = gentle;
  m.theta_rad = 0.35;  // 20 deg
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kHardLanding);
  m.theta_rad = 0.6;
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kCrashed);
  m = gentle;
  m.peak_gear_load_N = 2 * c.reserve_load_N;
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kCrashed);
  m = gentle;
  m.max_penetration_m = 1.5 * Model().gear.wheel_radius_m;  // the gear bottomed out
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kCrashed);
  m = gentle;
  m.fault_after_contact = "the pitch attitude reached 61 deg at t = 140 s";
  EXPECT_EQ(outcome(m), sim::LandingOutcome::kCrashed);
  EXPECT_NE(sim::JudgeLanding(m, c).reason.find("61 deg"), std::string::npos);
}

TEST(Landing, TheUpdraftRunFlownToTouchdownCrashes) {
  sim::SceneDef scene = LoadSceneNamed("run24-updraft5.toml");
  scene.sim.stop = sim::SceneDef::Sim::Stop::kTouchdown;
  const sim::RunResult r = sim::RunScene(Model(), scene);
  EXPECT_EQ(r.status, sim::RunStatus::kCrashed) << r.reason;
  ASSERT_TRUE(r.touchdown);
  EXPECT_EQ(r.touchdown->outcome, sim::LandingOutcome::kCrashed);
  EXPECT_GT(r.touchdown->vz_mps, Model().landing.reserve_sink_mps);
}

}  // namespace
}  // namespace vtol::test
