// Trim holds: started in trim at 40 kts level, with the guidance replaced by constant
// commands equal to the trim velocities, the FCS keeps the helicopter on its trim path for
// 120 s in still air while fuel burns. And the ODE body stays in the vertical plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helpers.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

TEST(TrimHold, FcsKeepsFortyKnotsLevelFor120Seconds) {
  const double v_mps = 40 * 0.51444;
  const sim::SimModel model = ModelWithConstantCommand(v_mps, 0, -250);
  // Still air, dt = 0.01 s; the trim force balancing the current weight keeps the trim
  // exact as fuel burns, so the burn is exactly the table's flow (with the reference mass
  // the FCS must first take out the lift of the fuel burned: TrimForce tests).
  sim::SceneDef scene;
  scene.aero.trim_force_mass = aero::TrimForceMass::kCurrent;
  sim::Simulation s(model, scene);
  const double x0 = s.signals().kin.x_m, mass0 = s.state().mass_kg;
  double worst_v = 0, worst_path = 0;
  while (s.state().t_s < 120 - 1e-9) {
    ASSERT_TRUE(s.Step());
    const auto& k = s.signals().kin;
    worst_v = std::max({worst_v, std::abs(k.vx_mps - v_mps), std::abs(k.vz_mps)});
    worst_path = std::max(
        {worst_path, std::abs(k.z_m + 250), std::abs(k.x_m - (x0 + v_mps * s.state().t_s))});
  }
  EXPECT_LT(worst_v, 0.01) << "largest velocity departure [m/s]";
  EXPECT_LT(worst_path, 0.05) << "largest departure from the trim path [m]";
  // Fuel burned at the level 40 kt fuel flow of Table B-II, 763.341 lb/hr.
  const double expected_burn_kg = 763.341 * 0.0001260 * 120;
  EXPECT_NEAR(mass0 - s.state().mass_kg, expected_burn_kg, 1e-6 * expected_burn_kg);
}

TEST(RigidBody, StaysInTheVerticalPlaneAndRotatesOnlyInPitch) {
  const sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  sim::Simulation s(Model(), scene);
  double worst = 0, pitch_rate_seen = 0;
  while (s.signals().kin.x_m < scene.sim.stop_x_m) {
    ASSERT_TRUE(s.Step());
    const plant::PlaneResidual r = plant::Residual(s.state().plant);
    worst = std::max({worst, std::abs(r.lateral_position_m), std::abs(r.lateral_velocity_mps),
                      std::abs(r.roll_rate_radps), std::abs(r.yaw_rate_radps)});
    pitch_rate_seen = std::max(pitch_rate_seen, std::abs(s.signals().kin.q_radps));
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(pitch_rate_seen, 1e-3) << "the run should pitch, or the test proves nothing";
}

}  // namespace
}  // namespace vtol::test
