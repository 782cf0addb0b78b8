// A study spec read and turned into cases: the grid's cartesian product, the Monte Carlo
// draws as a function of (seed, case) alone, settings that read back as the same doubles,
// and bad specs refused with the file, line and key.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/input_error.h"
#include "helpers.h"
#include "io/scene_file.h"
#include "study/spec.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSpec = R"(base = "BASE"
runs = 1000
seed = 7
[vary]
"initial.altitude_offset_m" = { dist = "normal", mean = 0.0, sd = 15.0 }
"wind.wx_mps"               = { dist = "uniform", low = -10.0, high = 10.0 }
[grid]
"initial.vx_offset_mps"     = { values = [-5.0, 0.0, 5.0] }
"wind.wz_mps"               = { from = -5.0, to = 5.0, steps = 11 }
)";

study::StudySpec Load(const TempDir& tmp, std::string text) {
  text.replace(text.find("BASE"), 4, ScenePath("run10-nominal.toml"));
  WriteFile(tmp.path() / "spec.toml", text);
  return study::LoadStudySpec(tmp.path() / "spec.toml");
}

TEST(StudySpec, TheGridIsACartesianProductWithRunsAtEveryPoint) {
  TempDir tmp;
  const study::StudySpec spec = Load(tmp, kSpec);
  EXPECT_EQ(spec.base, fs::path(ScenePath("run10-nominal.toml")));
  ASSERT_EQ(study::CaseCount(spec), 3u * 11u * 1000u);
  // Grid keys in key order, the last fastest; the Monte Carlo runs fastest of all.
  const auto at = [&](std::uint64_t i) { return study::CaseValues(spec, i); };
  ASSERT_EQ(at(0).size(), 4u);
  EXPECT_EQ(at(0)[0].key, "initial.vx_offset_mps");
  EXPECT_EQ(at(0)[1].key, "wind.wz_mps");
  EXPECT_EQ(at(0)[0].value, -5.0);
  EXPECT_EQ(at(0)[1].value, -5.0);
  EXPECT_EQ(at(999)[1].value, -5.0);
  EXPECT_EQ(at(1000)[1].value, -4.0);
  EXPECT_EQ(at(10 * 1000)[1].value, 5.0);  // the endpoint exactly
  EXPECT_EQ(at(11 * 1000)[0].value, 0.0);
  EXPECT_EQ(at(3 * 11 * 1000 - 1)[0].value, 5.0);
}

TEST(StudySpec, ACasesDrawsDependOnSeedAndCaseAlone) {
  TempDir tmp;
  const study::StudySpec spec = Load(tmp, kSpec);
  const auto alone = study::CaseValues(spec, 417);
  for (std::uint64_t i = 0; i < 417; ++i) (void)study::CaseValues(spec, i);
  const auto after = study::CaseValues(spec, 417);
  for (std::size_t k = 0; k < alone.size(); ++k) EXPECT_EQ(alone[k].value, after[k].value);
  study::StudySpec other_seed = spec;
  other_seed.seed = 8;
  EXPECT_NE(study::CaseValues(other_seed, 417)[2].value, alone[2].value);
  EXPECT_NE(study::CaseValues(spec, 418)[2].value, alone[2].value);
}

TEST(StudySpec, ACasesSettingsReadBackAsTheSameDoubles) {
  TempDir tmp;
  const study::StudySpec spec = Load(tmp, kSpec);
  const auto values = study::CaseValues(spec, 31337);
  const sim::SceneDef scene =
      io::LoadScene(ScenePath("run10-nominal.toml"), study::CaseSettings(values));
  EXPECT_EQ(scene.initial.vx_offset_mps, values[0].value);
  EXPECT_EQ(scene.wind.wz_mps, values[1].value);
  EXPECT_EQ(scene.initial.altitude_offset_m, values[2].value);
  EXPECT_EQ(scene.wind.wx_mps, values[3].value);
}

std::string Refusal(const std::string& text) {
  TempDir tmp;
  try {
    Load(tmp, text);
  } catch (const InputError& e) {
    const std::string m = e.what();
    return m.substr(m.find("spec.toml"));
  }
  return "";
}

TEST(StudySpec, BadSpecsAreRefusedWithFileLineAndKey) {
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 10\n[vary]\n\"initial.sd\" = { dist = \"normal\", "
                    "mean = 0, sd = 1 }\n"),
            "spec.toml:4: 'initial.sd' is not a numeric scene key (see vtolsim scene-keys)");
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 10\n[vary]\n\"wind.wx_mps\" = { dist = \"normal\", "
                    "mean = 0, sd = -1 }\n"),
            "spec.toml:4: 'wind.wx_mps': sd must be >= 0");
  EXPECT_EQ(
      Refusal("base = \"BASE\"\n[grid]\n\"wind.wx_mps\" = { from = 5, to = -5, steps = 3 }\n"),
      "spec.toml:3: 'wind.wx_mps': from must be below to");
  EXPECT_EQ(Refusal("base = \"BASE\"\n[vary]\n\"wind.wx_mps\" = { dist = \"uniform\", low = 0, "
                    "high = 1 }\n"),
            "spec.toml:2: [vary] draws `runs` cases: say how many (runs = N)");
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 5\n[grid]\n\"wind.wx_mps\" = { values = [1] }\n"
                    "[vary]\n\"wind.wx_mps\" = { dist = \"uniform\", low = 0, high = 1 }\n"),
            "spec.toml:6: 'wind.wx_mps' is varied twice");
  EXPECT_EQ(Refusal("base = \"BASE\"\nrunz = 5\n"),
            "spec.toml:2: 'runz' unknown key (base, runs, seed, [vary], [grid], [envelope])");
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 5\n[vary]\n\"wind.wx_mps\" = { dist = \"gauss\" }\n"),
            "spec.toml:4: 'wind.wx_mps'.dist must be \"uniform\", \"normal\", "
            "\"truncated-normal\" or \"choice\"");
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 200000000\n[vary]\n\"wind.wx_mps\" = { dist = "
                    "\"uniform\", low = 0, high = 1 }\n"),
            "spec.toml: more than 100000000 cases: a typo, not a plan?");
  EXPECT_EQ(Refusal("base = \"BASE\"\nruns = 5\n"),
            "spec.toml: nothing is varied: give [vary] (with runs) or [grid]");
}

}  // namespace
}  // namespace vtol::test
