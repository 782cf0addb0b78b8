// A velocity command of the caller's (Simulation::SetCommand, RunOptions::command_law, what
// the Python package's guidance laws use) flies in place of the guidance's for one step only,
// through the same command limits, and the guidance's own command given back flies the
// guidance's run exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

TEST(CommandOverride, TheGuidancesOwnCommandGivenBackFliesTheSameRun) {
  const sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  const sim::RunResult built_in = sim::RunScene(Model(), scene);
  sim::RunOptions options;
  options.command_law = [](const sim::Simulation& s) -> std::optional<guidance::VelocityCommand> {
    return s.signals().guidance.command;
  };
  const sim::RunResult echoed = sim::RunScene(Model(), scene, options);
  ASSERT_EQ(echoed.log.size(), built_in.log.size());
  EXPECT_EQ(echoed.terminal.errors.dh_m, built_in.terminal.errors.dh_m);
  EXPECT_EQ(echoed.terminal.errors.dvz_mps, built_in.terminal.errors.dvz_mps);
  EXPECT_EQ(echoed.log.back().x_m, built_in.log.back().x_m);
}

TEST(CommandOverride, ACommandIsLimitedAndShownInTheSignals) {
  sim::Simulation sim(Model(), LoadSceneNamed("run11-high50.toml"));
  sim.SetCommand(guidance::VelocityCommand{1000, -1000});
  EXPECT_EQ(sim.signals().command.vxc_mps, sim.model().command_limits.vxc_max_mps);
  EXPECT_EQ(sim.signals().command.vzc_mps, sim.model().command_limits.vzc_min_mps);
  sim.SetCommand(std::nullopt);
  EXPECT_NEAR(sim.signals().command.vxc_mps, 25.0, 1.0);  // the guidance's again
}

TEST(CommandOverride, ACommandRefusedByTheHealthCheckIsForThatStepOnly) {
  sim::Simulation sim(Model(), LoadSceneNamed("run11-high50.toml"));
  sim.SetCommand(guidance::VelocityCommand{NAN, 0});
  EXPECT_FALSE(sim.Step());  // non-finite loads, refused before the engine saw them
  ASSERT_TRUE(sim.fault().has_value());
  EXPECT_EQ(sim.state().steps, 0);
  EXPECT_TRUE(sim.Step());  // the guidance's command flies the next step
  EXPECT_EQ(sim.state().steps, 1);
  EXPECT_TRUE(std::isfinite(sim.signals().command.vxc_mps));
}

}  // namespace
}  // namespace vtol::test
