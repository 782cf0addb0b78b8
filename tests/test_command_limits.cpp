// The guidance commands are bounded (the vehicle file's [commands]; the YHC-1A's are the
// tables' edges). In run 24 eqs. (16)-(17)
// command a descent of up to 115 m/s; limited, the flight does not change, because the
// collective already sits on its stop, and the seconds on the limit are counted.
#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

double MaxVzc(const sim::RunResult& r) {
  double m = -1e9;
  for (const sim::LogRow& row : r.log) m = std::max(m, row.vzc_mps);
  return m;
}

TEST(CommandLimits, BoundTheUpdraftRunsDescentCommandWithoutChangingTable4) {
  sim::SceneDef limited = LoadSceneNamed("run24-updraft5.toml"), unlimited = limited;
  unlimited.vehicle.Set("commands.vzc_max_mps", 1e9);
  const sim::RunResult a = sim::RunScene(Model(), limited);
  const sim::RunResult b = sim::RunScene(Model(), unlimited);
  EXPECT_LE(MaxVzc(a), Model().command_limits.vzc_max_mps);
  EXPECT_GT(MaxVzc(b), 100);
  EXPECT_GT(a.limits.vzc_max_s, 10);
  EXPECT_EQ(b.limits.vzc_max_s, 0);
  EXPECT_EQ(a.terminal.errors.dh_m, b.terminal.errors.dh_m);
  EXPECT_EQ(a.terminal.errors.dvz_mps, b.terminal.errors.dvz_mps);
}

TEST(CommandLimits, ATightLimitIsFlownToAndCounted) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.vehicle.Set("commands.vzc_max_mps", 1.0);  // the glide needs 2.5 m/s
  const sim::RunResult r = sim::RunScene(Model(), scene);
  EXPECT_LE(MaxVzc(r), 1.0);
  EXPECT_GT(r.limits.vzc_max_s, 50);
  ASSERT_TRUE(r.passed_stop_x);
  EXPECT_GT(r.terminal.errors.dh_m, 50) << "held high by the limit";
}

}  // namespace
}  // namespace vtol::test
