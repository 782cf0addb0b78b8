// vtolsim sweep: a study's statistics against a closed form, its rows against single runs,
// its independence of the number of workers, and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

double TerminalDh(const std::string& settings, const TempDir& tmp, const std::string& name) {
  const fs::path out = tmp.path() / name;
  const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --no-plots --dt 0.02 " +
                            settings + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(ReadFile(out / "summary.json"))["terminal"]["dh_m"];
}

fs::path WriteSpec(const TempDir& tmp, const std::string& body) {
  const fs::path spec = tmp.path() / "spec.toml";
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") + "\"\n" + body);
  return spec;
}

// With only dh_i ~ N(0, sd) varied and dh_f linear in dh_i over that range, the sd of dh_f
// is the slope (from two deterministic runs) times sd; the mean is the nominal's dh_f.
TEST(Sweep, TheSpreadOfTheTerminalErrorIsTheSlopeTimesTheInputSpread) {
  TempDir tmp;
  constexpr int kCases = 400;
  constexpr double kSd = 5;
  const fs::path spec = WriteSpec(tmp,
                                  "runs = 400\nseed = 3\n[vary]\n"
                                  "\"initial.altitude_offset_m\" = { dist = \"normal\", "
                                  "mean = 0, sd = 5 }\n");
  const fs::path out = tmp.path() / "sweep";
  const auto r = RunVtolsim("sweep " + spec.string() + " --no-plots --set sim.dt_s=0.02 --out " +
                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto dh = CsvColumn(out / "cases.csv", "terminal.dh_m");
  ASSERT_EQ(dh.size(), static_cast<std::size_t>(kCases));
  double mean = 0, var = 0;
  for (const double x : dh) mean += x / kCases;
  for (const double x : dh) var += (x - mean) * (x - mean) / (kCases - 1);
  const double slope = (TerminalDh("--set initial.altitude_offset_m=5", tmp, "up") -
                        TerminalDh("--set initial.altitude_offset_m=-5", tmp, "down")) /
                       (2 * kSd);
  const double nominal = TerminalDh("", tmp, "nominal");
  const double sd_expected = std::abs(slope) * kSd;
  EXPECT_NEAR(std::sqrt(var), sd_expected, 5 * sd_expected / std::sqrt(2.0 * kCases));
  EXPECT_NEAR(mean, nominal, 5 * sd_expected / std::sqrt(kCases));
}

TEST(Sweep, RowsDoNotDependOnTheWorkersAndMatchTheCaseFlownAlone) {
  TempDir tmp;
  const fs::path spec =
      WriteSpec(tmp,
                "runs = 3\nseed = 9\n[vary]\n\"wind.wx_mps\" = { dist = \"uniform\", "
                "low = -10, high = 10 }\n[grid]\n\"initial.vz_offset_mps\" = { values = "
                "[-1, 1] }\n");
  const fs::path one = tmp.path() / "one", two = tmp.path() / "two";
  ASSERT_EQ(
      RunVtolsim("sweep " + spec.string() + " --no-plots --jobs 1 --out " + one.string()).exit_code,
      0);
  ASSERT_EQ(
      RunVtolsim("sweep " + spec.string() + " --no-plots --jobs 2 --out " + two.string()).exit_code,
      0);
  EXPECT_EQ(ReadFile(one / "cases.csv"), ReadFile(two / "cases.csv"));
  EXPECT_EQ(ReadFile(one / "spec.toml"), ReadFile(spec));
  // Case 4 (grid point 1, run 1) flown by hand with its values: the same terminal error.
  const auto wx = CsvColumn(one / "cases.csv", "wind.wx_mps");
  const auto vz = CsvColumn(one / "cases.csv", "initial.vz_offset_mps");
  ASSERT_EQ(wx.size(), 6u);
  EXPECT_EQ(vz[4], 1.0);
  std::ostringstream settings;
  settings.precision(17);
  settings << "--set initial.vz_offset_mps=" << vz[4] << " --set wind.wx_mps=" << wx[4];
  const fs::path alone = tmp.path() / "alone";
  ASSERT_EQ(RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --no-plots " + settings.str() +
                       " --out " + alone.string())
                .exit_code,
            0);
  const double dh = nlohmann::json::parse(ReadFile(alone / "summary.json"))["terminal"]["dh_m"];
  EXPECT_EQ(CsvColumn(one / "cases.csv", "terminal.dh_m")[4], dh);
}

TEST(Sweep, ADrawOutsideAKeysRangeIsAnInvalidRowNotAFailure) {
  TempDir tmp;
  const fs::path spec = WriteSpec(tmp,
                                  "runs = 30\nseed = 1\n[vary]\n\"initial.mass_factor\" = "
                                  "{ dist = \"normal\", mean = 1, sd = 0.5 }\n");
  const fs::path out = tmp.path() / "out";
  const auto r = RunVtolsim("sweep " + spec.string() + " --no-plots --set sim.dt_s=0.05 --out " +
                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" invalid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'initial.mass_factor' must lie in [0.5, 1.5]"), std::string::npos);
  EXPECT_EQ(CsvColumn(out / "cases.csv", "case").size(), 30u);
}

TEST(Sweep, ABadSpecExitsTwoAndWritesNothing) {
  TempDir tmp;
  const fs::path spec = WriteSpec(tmp,
                                  "runs = 3\n[vary]\n\"wind.wx_mps\" = { dist = "
                                  "\"normal\", mean = 0, sd = -2 }\n");
  const fs::path out = tmp.path() / "out";
  const auto r = RunVtolsim("sweep " + spec.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("spec.toml:4: 'wind.wx_mps': sd must be >= 0"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A base scene that cannot be read is the sweep's error, not every case's.
  WriteFile(spec,
            "base = \"missing.toml\"\nruns = 3\n[vary]\n\"wind.wx_mps\" = { dist = "
            "\"uniform\", low = 0, high = 1 }\n");
  const auto missing = RunVtolsim("sweep " + spec.string() + " --out " + out.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("missing.toml: cannot open the base scene"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace vtol::test
