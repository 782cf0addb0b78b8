// The command line: outputs, determinism, and bad input rejected with exit code 2, a
// message naming the problem, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

TEST(Cli, RunWritesLogAndSummary) {
  TempDir tmp;
  const auto r = RunVtolsim("run " + ScenePath("run11-high50.toml") + " --out " +
                            (tmp.path() / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = ReadFile(tmp.path() / "out/log.csv");
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "t_s,x_m,z_m,h_m,vx_mps,vz_mps,theta_deg,q_dps,de_cm,dc_cm,mass_kg,vxc_mps,vzc_mps,"
            "zn_m,hn_m,vx_air_mps,vz_air_mps,xn_m,gear_load_N,wx_mps,wz_mps,gust_x_mps,"
            "gust_z_mps,windsock_wx_mps,x_nav_m,h_nav_m,vx_nav_mps,vz_nav_mps,"
            "vx_beyond_table_mps,vz_beyond_table_mps,phase");
  const std::string first_row =
      log.substr(log.find('\n') + 1, log.find('\n', log.find('\n') + 1) - log.find('\n') - 1);
  EXPECT_EQ(first_row.substr(first_row.rfind(',') + 1), "level");
  const auto summary = nlohmann::json::parse(ReadFile(tmp.path() / "out/summary.json"));
  EXPECT_EQ(summary["scene"], "run11-high50");
  EXPECT_EQ(summary["terminal"]["x_m"], -600.0);
  EXPECT_NEAR(summary["terminal"]["dh_m"].get<double>(), 0.40, 0.02);
  for (const char* key :
       {"collective_min_s", "collective_max_s", "longitudinal_min_s", "longitudinal_max_s"}) {
    EXPECT_TRUE(summary["limits"].contains(key)) << key;
  }
  EXPECT_GT(summary["fuel_burned_kg"].get<double>(), 0);
  EXPECT_TRUE(summary.contains("outside_table_s"));
  // No temporary directory left beside the output.
  for (const auto& e : fs::directory_iterator(tmp.path())) EXPECT_EQ(e.path().filename(), "out");
}

TEST(Cli, SameSceneTwiceGivesByteIdenticalOutputs) {
  TempDir tmp;
  for (const char* out : {"a", "b"}) {
    const auto r = RunVtolsim("run " + ScenePath("run22-shear_head.toml") + " --out " +
                              (tmp.path() / out).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = ReadFile(tmp.path() / "a/log.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, ReadFile(tmp.path() / "b/log.csv"));
  // The summaries differ only in the command line recorded (its --out).
  auto summary = [&](const char* out) {
    auto j = nlohmann::json::parse(ReadFile(tmp.path() / out / "summary.json"));
    j["provenance"].erase("command");
    return j;
  };
  EXPECT_EQ(summary("a"), summary("b"));
}

TEST(Cli, LogEveryThinsTheLogAndKeepsTheLastRow) {
  TempDir tmp;
  ASSERT_EQ(RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --log-every 100 --out " +
                       (tmp.path() / "o").string())
                .exit_code,
            0);
  const std::string log = ReadFile(tmp.path() / "o/log.csv");
  const auto lines = std::count(log.begin(), log.end(), '\n');
  EXPECT_GT(lines, 110);
  EXPECT_LT(lines, 125);
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* cmd : {"--help", "run --help", "table4 --help", "compare --help", "gains --help",
                          "trim --help", "plot --help"}) {
    const auto r = RunVtolsim(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd << "\n" << r.output;
  }
}

TEST(Cli, AnUnknownCommandIsNamedAsSuch) {
  // It was "A subcommand is required", which the command line had given.
  for (const char* args : {"nosuchcommand", "rnu scenes/run10-nominal.toml"}) {
    const auto r = RunVtolsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    const std::string word = std::string(args).substr(0, std::string(args).find(' '));
    EXPECT_NE(r.output.find("'" + word + "' is not a vtolsim command (the commands: run, table4,"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("Run vtolsim --help"), std::string::npos) << r.output;
  }
  const auto none = RunVtolsim("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("A subcommand is required"), std::string::npos) << none.output;
}

TEST(Cli, GainsPrintsTable3BesideTheSynthesisAndWritesJson) {
  TempDir tmp;
  const auto r = RunVtolsim("gains --at -3200,-1000 --json " + (tmp.path() / "g.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(tmp.path() / "g.json"));
  ASSERT_EQ(j["points"].size(), 9u);  // Table 3's seven ranges and the two asked for
  EXPECT_EQ(j["points"][0]["x_m"], -3500.0);
  EXPECT_NEAR(j["points"][0]["c_vz_per_s"].get<double>(), 0.0085, 0.02 * 0.0085);
  EXPECT_EQ(j["points"][0]["table3"]["c_vz_per_s"], 0.0085);
  EXPECT_TRUE(j["points"][8]["table3"].is_null());
  EXPECT_EQ(RunVtolsim("gains --at -100").exit_code, 2);  // beyond start-flare
}

TEST(Cli, Table4WritesItsJson) {
  TempDir tmp;
  const auto r = RunVtolsim("table4 --json " + (tmp.path() / "t4.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(tmp.path() / "t4.json"));
  ASSERT_EQ(j["runs"].size(), 15u);
  const auto& run11 = j["runs"][1];
  EXPECT_EQ(run11["run"], 11);
  EXPECT_EQ(run11["report"]["dh_m"], 0.40);
  EXPECT_TRUE(run11["ours"].contains("dvz_mps"));
  EXPECT_TRUE(run11["limits"].contains("collective_min_s"));
  EXPECT_NE(r.output.find("187.93"), std::string::npos);
}

TEST(Cli, ACrashExitsWithItsOwnCodeAndSaysSo) {
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  const auto r = RunVtolsim("run " + ScenePath("run24-updraft5.toml") +
                            " --stop touchdown --no-plots --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;  // exited 0 with status reached-stop before
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["status"], "crashed");
  EXPECT_EQ(summary["touchdown"]["outcome"], "crashed");
  EXPECT_NE(summary["reason"].get<std::string>().find("sink rate"), std::string::npos);
  const auto t = RunVtolsim("table4 --stop touchdown");
  EXPECT_EQ(t.exit_code, 3) << t.output;
  EXPECT_NE(t.output.find("| crashed"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("| landed"), std::string::npos) << t.output;
}

// A bad scene, given as TOML text, must be refused with exit code 2, a message that
// contains `expect_in_message`, and no output directory.
void ExpectRejected(const std::string& toml, const std::string& expect_in_message) {
  TempDir tmp;
  const fs::path scene = tmp.path() / "bad.toml";
  WriteFile(scene, toml);
  const fs::path out = tmp.path() / "out";
  const auto r = RunVtolsim("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << toml << "\n" << r.output;
  EXPECT_NE(r.output.find(expect_in_message), std::string::npos) << "message: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << toml;
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1)
      << "only the scene file should be there";
}

TEST(CliBadInput, MissingSceneFile) {
  TempDir tmp;
  const auto r = RunVtolsim("run " + (tmp.path() / "nope.toml").string() + " --out " +
                            (tmp.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("nope.toml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "o"));
}

TEST(CliBadInput, MalformedToml) {
  ExpectRejected("name = \"x\"\n[sim\ndt_s = 0.01\n", "bad.toml:2");
}
TEST(CliBadInput, UnknownKey) {
  ExpectRejected("[sim]\ndt_s = 0.01\nstep = 3\n", "bad.toml:3: 'sim.step' unknown key");
}
TEST(CliBadInput, UnknownTable) {
  ExpectRejected("[weather]\nwx_mps = 1\n", "'weather' unknown key");
}
TEST(CliBadInput, NonNumericValue) {
  ExpectRejected("[initial]\nmass_factor = \"heavy\"\n", "'initial.mass_factor' must be a number");
}
TEST(CliBadInput, NonFiniteValue) {
  ExpectRejected("[wind]\nwx_mps = nan\n", "'wind.wx_mps' must be finite");
}
TEST(CliBadInput, InfiniteValue) {
  ExpectRejected("[initial]\nmass_factor = inf\n", "'initial.mass_factor' must be finite");
}
TEST(CliBadInput, MassFactorNotPositive) {
  ExpectRejected("[initial]\nmass_factor = 0\n", "'initial.mass_factor' must lie in [0.5, 1.5]");
}
TEST(CliBadInput, ANominalThatAdmitsNoPathNamesItsKey) {
  // Each value is in its range; together they leave no room for the hold before x = 0.
  ExpectRejected("[nominal]\nhold_s = 60\nflare_end_h_m = 5\n",
                 "bad.toml:2: 'nominal.hold_s, nominal.flare_end_h_m': nominal trajectory: the "
                 "flare starts 600 m before x = 0, and its deceleration of 0.8 m/s^2, the hold "
                 "and the shortest final deceleration need 775 m");
}
TEST(CliBadInput, ARunThatWouldLogTooManyRowsIsRefusedBeforeItStarts) {
  ExpectRejected("[sim]\nmax_time_s = 3600\ndt_s = 0.0001\n",
                 "bad.toml:3: 'sim.dt_s, sim.max_time_s': max_time_s / dt_s = 3.6e+07 steps, "
                 "more than the");
}
TEST(CliBadInput, NegativeMassFactor) {
  ExpectRejected("[initial]\nmass_factor = -1.0\n", "mass_factor");
}
TEST(CliBadInput, StepNotPositive) {
  ExpectRejected("[sim]\ndt_s = 0\n", "'sim.dt_s' must lie in (0, 0.1]");
}
TEST(CliBadInput, StepTooLarge) {
  ExpectRejected("[sim]\ndt_s = 0.2\n", "'sim.dt_s' must lie in (0, 0.1]");
}
TEST(CliBadInput, StopRangeOutsideTheSchedule) {
  ExpectRejected("[sim]\nstop_x_m = -4000\n", "'sim.stop_x_m'");
}
TEST(CliBadInput, BadTrimVelocity) {
  ExpectRejected("[aero]\ntrim_velocity = \"ground\"\n", "'aero.trim_velocity' must be one of");
}
TEST(CliBadInput, PartialExpect) {
  ExpectRejected("[expect]\ndh_m = 1.0\n", "[expect] needs all of");
}

// A copy of the repository's tables with one file altered.
class BrokenTables {
 public:
  BrokenTables() {
    fs::copy(DataDir() / "tables", tmp_.path() / "tables");
    fs::copy(DataDir() / "vehicles", tmp_.path() / "vehicles");
  }
  fs::path dir() const { return tmp_.path(); }
  fs::path table(const std::string& name) const { return tmp_.path() / "tables" / name; }
  fs::path vehicle() const { return tmp_.path() / "vehicles" / "yhc-1a.toml"; }

 private:
  TempDir tmp_;
};

void ExpectTablesRejected(const BrokenTables& data, const std::string& expect_in_message) {
  TempDir out;
  const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --data " +
                            data.dir().string() + " --out " + (out.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(expect_in_message), std::string::npos) << "message: " << r.output;
  EXPECT_FALSE(fs::exists(out.path() / "o"));
}

TEST(CliBadInput, MissingTableFile) {
  BrokenTables data;
  fs::remove(data.table("table_b3_rod_1500fpm.csv"));
  ExpectTablesRejected(data, "table_b3_rod_1500fpm.csv: cannot open");
}

TEST(CliBadInput, NonNumberInATable) {
  BrokenTables data;
  std::string text = ReadFile(data.table("table_b2_rod_0fpm.csv"));
  text.replace(text.find("3.73135"), 7, "3.7x135");
  WriteFile(data.table("table_b2_rod_0fpm.csv"), text);
  ExpectTablesRejected(
      data, "table_b2_rod_0fpm.csv:4: column 'dc_o [in]': '3.7x135' is not a finite number");
}

// The vehicle file with its first `from` replaced by `to` is refused with `message`.
void ExpectVehicleEditRejected(const std::string& from, const std::string& to,
                               const std::string& message) {
  BrokenTables data;
  std::string text = ReadFile(data.vehicle());
  text.replace(text.find(from), from.size(), to);
  WriteFile(data.vehicle(), text);
  ExpectTablesRejected(data, message);
}

TEST(CliBadInput, VehicleFileWithAnUnknownKey) {
  ExpectVehicleEditRejected(
      "\nk_vz =", "\nk_vzz =", "yhc-1a.toml:38: 'fcs.k_vzz' unknown key (see docs/VEHICLES.md");
}

TEST(CliBadInput, VehicleFileWithAGainOfTheWrongSign) {
  ExpectVehicleEditRejected("k_vz = -3.3335", "k_vz = 3.3335",
                            "yhc-1a.toml:38: 'fcs.k_vz' must lie in [-10000, 0)");
}

TEST(CliBadInput, VehicleWhoseTravelCannotReachItsTrimTables) {
  ExpectVehicleEditRejected(
      "collective_max_cm = 32.512", "collective_max_cm = 5",
      "the trim tables' collective at 0 kt and -1500 ft/min (16.54 cm collective");
}

TEST(CliBadInput, NonMonotonicBreakpoints) {
  BrokenTables data;
  std::string text = ReadFile(data.table("table3_stored_guidance.csv"));
  text.replace(text.find("-1400,"), 6, "-3200,");
  WriteFile(data.table("table3_stored_guidance.csv"), text);
  ExpectTablesRejected(data, "range x breakpoints must strictly increase");
}

TEST(CliBadInput, RaggedTableRow) {
  BrokenTables data;
  std::string text = ReadFile(data.table("table_b4_rod_minus1500fpm.csv"));
  text.replace(text.find(",.56611"), 7, "");
  WriteFile(data.table("table_b4_rod_minus1500fpm.csv"), text);
  ExpectTablesRejected(data, "table_b4_rod_minus1500fpm.csv:2: expected 21 fields, found 20");
}

}  // namespace
}  // namespace vtol::test
