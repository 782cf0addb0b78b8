// A run's state is complete: a snapshot taken mid-run and restored into a fresh simulation
// continues bit for bit as the uninterrupted run, every state value and every logged
// signal at every step to the end (the ODE world is only a workspace).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "helpers.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

// Every value of the state, in a fixed order.
std::vector<double> StateValues(const sim::SimState& s) {
  std::vector<double> v{static_cast<double>(s.steps), s.t_s};
  const plant::RigidBodyState& b = s.plant.body;
  v.insert(v.end(), b.position_m.begin(), b.position_m.end());
  v.insert(v.end(), b.quaternion.begin(), b.quaternion.end());
  v.insert(v.end(), b.linear_velocity_mps.begin(), b.linear_velocity_mps.end());
  v.insert(v.end(), b.angular_velocity_radps.begin(), b.angular_velocity_radps.end());
  const plant::Kinematics& p = s.plant.point;
  v.insert(v.end(), {p.x_m, p.z_m, p.vx_mps, p.vz_mps, p.theta_rad, p.q_radps});
  const plant::GroundContact& g = s.plant.ground;
  v.insert(v.end(), {g.touching ? 1.0 : 0.0, g.load_N, g.penetration_m, g.clearance_m});
  v.insert(v.end(), {s.fcs.vx_err_int_m, s.fcs.theta_err_int_rad_s, s.fcs.vzc_int_m});
  v.insert(v.end(), {s.guidance.terminal ? 1.0 : 0.0, s.guidance.t_switch_s});
  v.push_back(s.touchdown ? 1.0 : 0.0);
  if (s.touchdown) {
    const fcs::WeightOnWheels& w = *s.touchdown;
    v.insert(v.end(), {w.contact_t_s, w.contact_theta_rad, w.contact_de_cm, w.contact_dc_cm,
                       w.collective_lowering_cm_per_s, w.derotation_radps});
  }
  v.insert(v.end(), {s.mass_kg, s.fuel_burned_kg});
  v.insert(v.end(), s.turbulence.u.begin(), s.turbulence.u.end());
  v.insert(v.end(), s.turbulence.w.begin(), s.turbulence.w.end());
  v.insert(v.end(), {s.turbulence.gust.wx_mps, s.turbulence.gust.wz_mps});
  v.insert(v.end(), s.navigation.drift.begin(), s.navigation.drift.end());
  v.insert(v.end(), s.navigation.error.begin(), s.navigation.error.end());
  for (const sim::NavAxes& m : s.navigation.recent) v.insert(v.end(), m.begin(), m.end());
  return v;
}

// Every signal the log records (sim/run.cpp), and the loads flown.
std::vector<double> SignalValues(const sim::StepSignals& s) {
  const plant::Kinematics& k = s.kin;
  return {k.x_m,
          k.z_m,
          k.vx_mps,
          k.vz_mps,
          k.theta_rad,
          k.q_radps,
          s.wind.wx_mps,
          s.wind.wz_mps,
          s.v_air_mps.x,
          s.v_air_mps.z,
          s.guidance.command.vxc_mps,
          s.guidance.command.vzc_mps,
          s.guidance.xn_m,
          s.guidance.zn_m,
          s.guidance.vxn_mps,
          s.guidance.vzn_mps,
          static_cast<double>(s.guidance.phase),
          s.command.vxc_mps,
          s.command.vzc_mps,
          s.controls.de_cm,
          s.controls.dc_cm,
          s.controls.de_unsaturated_cm,
          s.controls.dc_unsaturated_cm,
          s.controls.rate.vx_err_int_m,
          s.controls.rate.theta_err_int_rad_s,
          s.controls.rate.vzc_int_m,
          s.loads.force_N.x,
          s.loads.force_N.z,
          s.loads.moment_Nm,
          s.loads.lookup.trim.fuel_flow_kgps,
          s.loads.lookup.outside ? 1.0 : 0.0,
          s.gust.wx_mps,
          s.gust.wz_mps,
          s.sensed.x_m,
          s.sensed.z_m,
          s.sensed.vx_mps,
          s.sensed.vz_mps,
          s.velocity_error_mps.x,
          s.velocity_error_mps.z};
}

// One value per step: the state and the signals, as bits.
struct Frame {
  std::vector<std::uint64_t> bits;
  bool operator==(const Frame&) const = default;
};
Frame FrameOf(const sim::Simulation& sim) {
  Frame f;
  for (double x : StateValues(sim.state())) f.bits.push_back(std::bit_cast<std::uint64_t>(x));
  for (double x : SignalValues(sim.signals())) f.bits.push_back(std::bit_cast<std::uint64_t>(x));
  return f;
}

// Steps until the scene's end: start-flare passed, or (touchdown scenes) `until_s` flown,
// or a failed step. Returns the frame of every state from the one given on.
std::vector<Frame> Fly(sim::Simulation& sim, const sim::SceneDef& scene, double until_s) {
  std::vector<Frame> frames{FrameOf(sim)};
  const bool to_touchdown = scene.sim.stop == sim::SceneDef::Sim::Stop::kTouchdown;
  while (to_touchdown ? sim.state().t_s < until_s : sim.signals().kin.x_m < scene.sim.stop_x_m) {
    if (!sim.Step()) break;
    frames.push_back(FrameOf(sim));
  }
  return frames;
}

struct Resumed {
  std::vector<Frame> uninterrupted;  // from the start
  std::vector<Frame> restored;       // from the snapshot's step on
  long snapshot_step = 0;
  bool touching_at_snapshot = false;
  bool ever_touched = false;
};

// Flies the scene whole, and again from a snapshot taken at t = snapshot_s into a fresh
// simulation (the original destroyed first); `tamper` may change the restored state.
Resumed FlyAndResume(const sim::SceneDef& scene, double snapshot_s, double until_s,
                     void (*tamper)(sim::SimState&) = nullptr) {
  Resumed r;
  {
    sim::Simulation whole(Model(), scene);
    r.uninterrupted = Fly(whole, scene, until_s);
    r.ever_touched = whole.state().touchdown.has_value();
  }
  std::optional<sim::SimState> snapshot;
  {
    sim::Simulation first(Model(), scene);
    while (first.state().t_s < snapshot_s - 1e-9) EXPECT_TRUE(first.Step());
    snapshot = first.state();
    r.snapshot_step = first.state().steps;
    r.touching_at_snapshot = first.state().touchdown.has_value();
  }
  if (tamper) tamper(*snapshot);
  sim::Simulation resumed(Model(), scene, *snapshot);
  r.restored = Fly(resumed, scene, until_s);
  return r;
}

// The first step from the snapshot on at which the two runs differ, or -1.
long FirstDifference(const Resumed& r) {
  const auto n = static_cast<long>(r.restored.size());
  if (r.snapshot_step + n != static_cast<long>(r.uninterrupted.size())) return r.snapshot_step + n;
  for (long i = 0; i < n; ++i) {
    if (!(r.restored[i] == r.uninterrupted[r.snapshot_step + i])) return r.snapshot_step + i;
  }
  return -1;
}

TEST(Snapshot, RigidBodyResumesBitForBitToStartFlare) {
  const sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  const Resumed r = FlyAndResume(scene, 57.3, 0);
  EXPECT_GT(r.restored.size(), 5000u);
  EXPECT_EQ(FirstDifference(r), -1);
}

TEST(Snapshot, LandingResumesBitForBitBeforeAndAfterFirstContact) {
  const sim::SceneDef scene = LoadSceneNamed("landing.toml");
  const double until_s = 230;  // first contact at 218.09 s, at rest at 228.5 s
  const Resumed before = FlyAndResume(scene, 180, until_s);
  EXPECT_FALSE(before.touching_at_snapshot);
  EXPECT_TRUE(before.ever_touched);
  EXPECT_EQ(FirstDifference(before), -1);
  const Resumed after = FlyAndResume(scene, 219, until_s);
  EXPECT_TRUE(after.touching_at_snapshot);
  EXPECT_EQ(FirstDifference(after), -1);
}

TEST(Snapshot, PointMassesResumeBitForBit) {
  for (plant::PlantModel m : {plant::PlantModel::kPointMass, plant::PlantModel::kPointMassLag}) {
    sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
    scene.sim.model = m;
    const Resumed r = FlyAndResume(scene, 40, 0);
    EXPECT_GT(r.restored.size(), 5000u);
    EXPECT_EQ(FirstDifference(r), -1) << static_cast<int>(m);
  }
}

// The comparison can fail: one bit of one restored value is enough.
TEST(Snapshot, OneBitChangedInTheRestoredStateIsSeen) {
  const sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  const Resumed r = FlyAndResume(scene, 57.3, 0, [](sim::SimState& s) {
    double& v = s.plant.body.linear_velocity_mps[0];
    v = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) ^ 1u);
  });
  EXPECT_EQ(FirstDifference(r), r.snapshot_step);
  // ... and it does not stay in that bit: the runs part.
  ASSERT_EQ(r.restored.size() + r.snapshot_step, r.uninterrupted.size());
  EXPECT_NE(r.restored.back(), r.uninterrupted.back());
}

TEST(Snapshot, TurbulenceAndNavigationErrorsResumeBitForBit) {
  // The gust filters and the navigation system's drift and recent measurements are state.
  for (const char* name : {"turbulence-moderate.toml", "nav-errors.toml"}) {
    sim::SceneDef scene = LoadSceneNamed(name);
    const Resumed r = FlyAndResume(scene, 150.3, 200);
    EXPECT_GT(r.restored.size(), 4000u) << name;
    EXPECT_EQ(FirstDifference(r), -1) << name;
  }
}

}  // namespace
}  // namespace vtol::test
