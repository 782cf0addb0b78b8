// Batches of runs: a run that cannot be flown is that run's error in TryRunScenes (a study's
// case is a row whatever happens to it), and the batch's in RunScenes.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "helpers.h"
#include "sim/batch.h"

namespace vtol::test {
namespace {

TEST(Batch, ARunThatCannotBeFlownIsItsOwnErrorInTryRunScenes) {
  sim::SceneDef good = LoadSceneNamed("run10-nominal.toml");
  good.sim.dt_s = 0.05;
  sim::SceneDef bad = good;
  bad.nominal.hold_vx_mps = bad.nominal.cruise_vx_mps + 5;  // a nominal with no path
  const auto runs = sim::TryRunScenes(Model(), {good, bad, good}, 2);
  ASSERT_EQ(runs.size(), 3u);
  ASSERT_TRUE(runs[0].result);
  EXPECT_EQ(runs[0].result->status, sim::RunStatus::kReachedStop);
  EXPECT_FALSE(runs[1].result);
  EXPECT_TRUE(runs[1].bad_input);
  EXPECT_NE(runs[1].error.find("nominal trajectory"), std::string::npos) << runs[1].error;
  ASSERT_TRUE(runs[2].result);
  EXPECT_EQ(runs[2].result->terminal.errors.dh_m, runs[0].result->terminal.errors.dh_m);
  EXPECT_THROW(sim::RunScenes(Model(), {good, bad}, 2), InputError);
}

// A run without its log keeps the same figures and, at its stations, rows of the full log's.
TEST(Batch, ARunWithoutItsLogHasTheSameFiguresAndStationRows) {
  sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  scene.sim.dt_s = 0.02;
  const sim::RunResult full = sim::RunScene(Model(), scene);
  const sim::RunResult bare =
      sim::RunScene(Model(), scene, sim::WithoutLog({-3500, -2000.5, -600}));
  EXPECT_TRUE(bare.log.empty());
  EXPECT_EQ(bare.steps, full.steps);
  EXPECT_EQ(bare.terminal.errors.dh_m, full.terminal.errors.dh_m);
  EXPECT_EQ(bare.terminal.errors.dvz_mps, full.terminal.errors.dvz_mps);
  ASSERT_EQ(bare.at_stations.size(), 3u);
  EXPECT_EQ(bare.at_stations[0].h_m, full.log.front().h_m);  // the start itself
  for (const auto& at : bare.at_stations) {
    // Between the two logged rows around it.
    std::size_t k = 0;
    while (full.log[k].x_m < at.x_m - 1e-9) ++k;
    const double lo = std::min(full.log[k > 0 ? k - 1 : 0].h_m, full.log[k].h_m);
    const double hi = std::max(full.log[k > 0 ? k - 1 : 0].h_m, full.log[k].h_m);
    EXPECT_GE(at.h_m, lo - 1e-12) << at.x_m;
    EXPECT_LE(at.h_m, hi + 1e-12) << at.x_m;
  }
  EXPECT_NEAR(bare.at_stations[1].x_m, -2000.5, 1e-9);
}

// A study reads its rows' statuses back by the names runs print.
TEST(Batch, EveryRunStatusIsNamedBackAndAStudysOwnAreNot) {
  for (const sim::RunStatus s :
       {sim::RunStatus::kReachedStop, sim::RunStatus::kLanded, sim::RunStatus::kHardLanding,
        sim::RunStatus::kCrashed, sim::RunStatus::kDiverged, sim::RunStatus::kGroundImpact,
        sim::RunStatus::kLeftEnvelope, sim::RunStatus::kTimeout}) {
    EXPECT_EQ(sim::RunStatusNamed(sim::ToString(s)), s) << sim::ToString(s);
  }
  EXPECT_FALSE(sim::RunStatusNamed("invalid"));
  EXPECT_FALSE(sim::RunStatusNamed("error"));
}

}  // namespace
}  // namespace vtol::test
