// The approach as scene keys ([nominal]): a nominal of its own flies the guidance
// synthesized along it, to its own start-flare and through its own terminal phases, and
// Table 3 is kept to the report's approach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "base/input_error.h"
#include "guidance/nominal_trajectory.h"
#include "helpers.h"
#include "io/scene_file.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

using Schedule = sim::SceneDef::Guidance::Schedule;

TEST(NominalKeys, TheReportsApproachSpelledOutIsTheDefaultScene) {
  const sim::SceneDef spelled = io::ParseScene(
      "[nominal]\nstart_x_m = -3500\nstart_h_m = 250\ncruise_vx_mps = 25\n"
      "transition_start_x_m = -3000\ntransition_end_x_m = -2600\nglide_vz_mps = 2.5\n"
      "flare_start_h_m = 30\nhold_vx_mps = 5\n",
      "s.toml");
  EXPECT_EQ(spelled.guidance.schedule, Schedule::kTable3);
  EXPECT_EQ(spelled.sim.stop_x_m, -600);
  EXPECT_EQ(guidance::NominalTrajectory(spelled.nominal).FlareStartX(), -600);
}

TEST(NominalKeys, ANominalOfItsOwnFliesTheSynthesizedScheduleToItsOwnStartFlare) {
  const sim::SceneDef s = io::ParseScene("[nominal]\ncruise_vx_mps = 18\n", "s.toml");
  EXPECT_EQ(s.guidance.schedule, Schedule::kSynthesized);
  EXPECT_EQ(s.sim.stop_x_m, guidance::NominalTrajectory(s.nominal).FlareStartX());
  EXPECT_LT(s.sim.stop_x_m, -1000);  // the same glide rate at 18 m/s is steeper
  // The terminal phases' keys are not the approach's: Table 3 still flies.
  EXPECT_EQ(io::ParseScene("[nominal]\nhold_s = 10\n", "s.toml").guidance.schedule,
            Schedule::kTable3);
  // A stop range the file gives is kept.
  EXPECT_EQ(io::ParseScene("[nominal]\ncruise_vx_mps = 18\n[sim]\nstop_x_m = -1500\n", "s.toml")
                .sim.stop_x_m,
            -1500);
}

TEST(NominalKeys, TheGlideAsAnAngleSetsTheDescentRate) {
  const sim::SceneDef s = io::ParseScene("[nominal]\nglide_path_deg = 6\n", "s.toml");
  EXPECT_NEAR(s.nominal.glide_vz_mps, 25 * std::tan(6 * M_PI / 180), 1e-12);
  EXPECT_NE(SceneErrorOf("[nominal]\nglide_path_deg = 6\nglide_vz_mps = 2\n").find("give one"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[nominal]\nglide_path_deg = 20\n")
                .find("'nominal.glide_path_deg' gives a "
                      "descent of 9.1 m/s"),
            std::string::npos);
}

TEST(NominalKeys, Table3WithAnotherApproachIsRefusedNamingTheKeys) {
  const std::string e =
      SceneErrorOf("[guidance]\nschedule = \"table3\"\n[nominal]\ntransition_start_x_m = -3100\n");
  EXPECT_NE(e.find("s.toml:2: 'guidance.schedule, nominal.transition_start_x_m': TR-64's Table 3"),
            std::string::npos)
      << e;
  EXPECT_NE(SceneErrorOf("[nominal]\ncruise_vx_mps = 18\n[sim]\nstop_x_m = -600\n")
                .find("no later than its flare start (-1216"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[nominal]\nstart_x_m = -5000\n[sim]\nstop_x_m = -6000\n")
                .find("must lie after the nominal's start"),
            std::string::npos);
}

// Flies the scene to touchdown; the largest change of a command between two steps.
double LargestCommandStep(const sim::RunResult& r) {
  double step = 0;
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    step = std::max({step, std::abs(r.log[i].vxc_mps - r.log[i - 1].vxc_mps),
                     std::abs(r.log[i].vzc_mps - r.log[i - 1].vzc_mps)});
  }
  return step;
}

TEST(NominalKeys, A35KnotApproachAndASixDegreeGlideLandOnTheSpotWithoutCommandJumps) {
  for (const std::string setting : {"nominal.cruise_vx_mps=18", "nominal.glide_path_deg=6"}) {
    const sim::SceneDef scene =
        io::LoadScene(ScenePath("landing.toml"), {setting, "sim.max_time_s=900"});
    const sim::RunResult r = sim::RunScene(Model(), scene);
    EXPECT_EQ(r.status, sim::RunStatus::kLanded) << setting << ": " << r.reason;
    ASSERT_TRUE(r.touchdown) << setting;
    EXPECT_LT(std::abs(r.touchdown->x_m), 2.0) << setting;
    // At 100 steps a second, a command that follows the nominal moves by a few cm/s a
    // step; the 7 m/s jump of a terminal law flying another nominal would show.
    EXPECT_LT(LargestCommandStep(r), 0.05) << setting;
    EXPECT_TRUE(r.passed_stop_x);
    EXPECT_LT(std::abs(r.terminal.errors.dh_m), 0.05) << setting;
  }
}

}  // namespace
}  // namespace vtol::test
