// --set KEY=VALUE: any scene key from the command line, read as the scene file's own keys
// are (the same checks and messages, naming the setting), recorded in the run's scene.toml.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

TEST(SetOption, AnAltitudeOffsetSetOnTheNominalFliesRun11) {
  TempDir tmp;
  const fs::path set = tmp.path() / "set", file = tmp.path() / "file";
  const auto a = RunVtolsim("run " + ScenePath("run10-nominal.toml") +
                            " --no-plots --set initial.altitude_offset_m=50 --out " + set.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b =
      RunVtolsim("run " + ScenePath("run11-high50.toml") + " --no-plots --out " + file.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(ReadFile(set / "log.csv"), ReadFile(file / "log.csv"));
  EXPECT_NE(ReadFile(set / "scene.toml").find("altitude_offset_m = 50\n"), std::string::npos);
  // The resolved scene flies the same run again, without the setting.
  const fs::path again = tmp.path() / "again";
  const auto c =
      RunVtolsim("run " + (set / "scene.toml").string() + " --no-plots --out " + again.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(ReadFile(set / "log.csv"), ReadFile(again / "log.csv"));
}

TEST(SetOption, ChoicesAreBareWordsAndTable4SetsEveryScene) {
  TempDir tmp;
  const fs::path by_set = tmp.path() / "set.json", by_option = tmp.path() / "option.json";
  const auto a = RunVtolsim("table4 --set aero.trim_velocity=air --set sim.dt_s=0.02 --json " +
                            by_set.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = RunVtolsim("table4 --trim-velocity air --dt 0.02 --json " + by_option.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto runs_a = nlohmann::json::parse(ReadFile(by_set))["runs"];
  const auto runs_b = nlohmann::json::parse(ReadFile(by_option))["runs"];
  ASSERT_EQ(runs_a.size(), 15u);
  EXPECT_EQ(runs_a, runs_b);
}

void ExpectSetRejected(const std::string& setting, const std::string& expect_in_message,
                       const std::string& more_args = "") {
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --set '" + setting + "' " +
                            more_args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << setting << "\n" << r.output;
  EXPECT_NE(r.output.find(expect_in_message), std::string::npos) << "message: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << setting;
}

TEST(SetOption, BadSettingsAreRefusedNamingTheSettingAndNothingIsWritten) {
  ExpectSetRejected("initial.mass_factor=0",
                    "--set initial.mass_factor=0: 'initial.mass_factor' must lie in [0.5, 1.5]");
  ExpectSetRejected("initial.mass_fraction=1",
                    "--set initial.mass_fraction=1: "
                    "'initial.mass_fraction' unknown key");
  ExpectSetRejected("sim.dt_s=fast", "--set sim.dt_s=fast: 'sim.dt_s' must be a number");
  ExpectSetRejected("wind.wx_mps=nan", "--set wind.wx_mps=nan: 'wind.wx_mps' must be finite");
  ExpectSetRejected("aero.trim_velocity=ground",
                    "'aero.trim_velocity' must be one of \"inertial\", \"air\", not \"ground\"");
  ExpectSetRejected("mass_factor", "--set mass_factor: expected KEY=VALUE");
  ExpectSetRejected("initial=3", "--set initial=3: 'initial' must be a table");
  // Each in range, together no path: both keys named, from the first setting.
  ExpectSetRejected("nominal.hold_s=60",
                    "--set nominal.hold_s=60: 'nominal.hold_s, nominal.flare_end_h_m': nominal "
                    "trajectory: the flare starts 600 m before x = 0",
                    "--set nominal.flare_end_h_m=5");
}

}  // namespace
}  // namespace vtol::test
