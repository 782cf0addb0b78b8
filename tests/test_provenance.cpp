// A run can be trusted and repeated from its own files: the version and commit, the command
// line, the data directory with a SHA-256 of every table, the schedule flown; scene.toml
// flies the same run again, byte for byte; the plots re-drawn from the run directory are
// the ones `run` drew.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "helpers.h"
#include "io/provenance.h"
#include "io/scene_file.h"
#include "io/scene_writer.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

TEST(Provenance, Sha256OfAKnownText) {
  TempDir tmp;
  WriteFile(tmp.path() / "abc", "abc");  // FIPS 180-2, appendix B.1
  EXPECT_EQ(io::Sha256Hex(tmp.path() / "abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Provenance, VersionNamesTheCommit) {
  const auto r = RunVtolsim("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("vtolsim ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(commit "), std::string::npos) << r.output;
}

TEST(Provenance, TheSummaryRecordsWhereEveryNumberCameFrom) {
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  ASSERT_EQ(
      RunVtolsim("run " + ScenePath("run11-high50.toml") + " --no-plots --out " + out.string())
          .exit_code,
      0);
  const auto p = nlohmann::json::parse(ReadFile(out / "summary.json"))["provenance"];
  EXPECT_FALSE(p["version"].get<std::string>().empty());
  EXPECT_FALSE(p["commit"].get<std::string>().empty());
  EXPECT_NE(p["command"].get<std::string>().find("run11-high50.toml"), std::string::npos);
  EXPECT_EQ(fs::path(p["data_dir"].get<std::string>()), fs::absolute(DataDir()).lexically_normal());
  const auto& sha = p["table_sha256"];
  // The vehicle file, its three trim tables, Table 2 and Table 3.
  EXPECT_EQ(sha.size(), 6u);
  EXPECT_TRUE(sha.contains("vehicles/yhc-1a.toml"));
  for (const auto& [file, digest] : sha.items()) {
    EXPECT_EQ(digest, io::Sha256Hex(DataDir() / file)) << file;
  }
  EXPECT_EQ(p["schedule_flown"]["kind"], "stored");
  EXPECT_EQ(p["schedule_flown"]["file"], "tables/table3_stored_guidance.csv");
  EXPECT_EQ(p["schedule_flown"]["label"], "nominal (Table 3)");
}

TEST(Provenance, TheResolvedSceneReadsBackAsItself) {
  sim::SceneDef scene = io::ParseScene("", "x.toml");
  // What a multi-line or literal TOML string would lose: a leading newline, a quote run.
  scene.description = "\nA'''b\" \\ \ttab";
  scene.wind.wx_shear_per_s = 0.1 / 3;  // a number with no short decimal
  scene.guidance.dz_0_m = 2.5;
  scene.expect = sim::TerminalErrors{0.4, -0.05, 0.26};
  // The disturbances' optional keys, a profile over range and altitude, and gusts of both
  // kinds.
  scene.turbulence.model = sim::TurbulenceDef::Model::kVonKarman;
  scene.turbulence.w20_mps = 0.1 / 7;
  scene.turbulence.sigma_u_mps = scene.turbulence.sigma_w_mps = 1.5;
  scene.turbulence.scale_u_m = scene.turbulence.scale_w_m = 300;
  // A nominal of its own, with the glide as an angle: the synthesized schedule flies it.
  scene.glide_path_deg = 6;
  scene.nominal.glide_vz_mps = scene.nominal.cruise_vx_mps * std::tan(6 * M_PI / 180);
  scene.guidance.schedule = sim::SceneDef::Guidance::Schedule::kSynthesized;
  scene.sim.stop_x_m = -710;
  scene.wind.profile = {{0, 100, 250}, {-3000, 0}, {1, 2, 3, 4, 5, 6.5}, {0, 0, 0, 0.1, 0.2, 0.3}};
  scene.gusts = {{sim::DiscreteGust::Axis::kZ, sim::DiscreteGust::Start::kRange, -2000, 120, 3},
                 {sim::DiscreteGust::Axis::kX, sim::DiscreteGust::Start::kTime, 30, 4.5, -2}};
  const std::string text = io::FormatResolvedScene(scene, Model());
  const sim::SceneDef back = io::ParseScene(text, "scene.toml");
  EXPECT_EQ(back.description, scene.description);
  EXPECT_EQ(back.wind.wx_shear_per_s, scene.wind.wx_shear_per_s);
  EXPECT_EQ(back.wind.profile.wx_mps, scene.wind.profile.wx_mps);
  EXPECT_EQ(back.wind.profile.x_m, scene.wind.profile.x_m);
  ASSERT_EQ(back.gusts.size(), 2u);
  EXPECT_EQ(back.gusts[1].start, sim::DiscreteGust::Start::kTime);
  EXPECT_EQ(back.gusts[1].length, 4.5);
  EXPECT_EQ(back.turbulence.w20_mps, scene.turbulence.w20_mps);
  EXPECT_EQ(io::FormatResolvedScene(back, Model()), text);
  // Every numeric key the reader knows is written (a gust's, in its [[gust]]; the glide
  // as the angle it was given as).
  for (const io::SceneKey& key : io::SceneKeys()) {
    if (key.name == "nominal.glide_vz_mps") continue;
    const std::string name = key.name.substr(key.name.rfind('.') + 1);
    EXPECT_NE(text.find("\n" + name + " = "), std::string::npos) << key.name;
  }
}

// Runs `args` into DIR, then DIR/scene.toml into DIR2: the logs must be the same bytes.
void ExpectReproduced(const std::string& args) {
  TempDir tmp;
  const fs::path first = tmp.path() / "first", again = tmp.path() / "again";
  const auto a = RunVtolsim(args + " --no-plots --out " + first.string());
  ASSERT_TRUE(a.exit_code == 0) << a.output;
  const auto b =
      RunVtolsim("run " + (first / "scene.toml").string() + " --no-plots --out " + again.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(ReadFile(first / "log.csv"), ReadFile(again / "log.csv")) << args;
  EXPECT_EQ(ReadFile(first / "scene.toml"), ReadFile(again / "scene.toml")) << args;
}

TEST(Provenance, SceneTomlReproducesARunWithOverrides) {
  ExpectReproduced("run " + ScenePath("run22-shear_head.toml") +
                   " --dt 0.02 --trim-velocity air --schedule synthesized");
}

TEST(Provenance, SceneTomlReproducesALanding) {
  ExpectReproduced("run " + ScenePath("landing.toml"));
}

TEST(Provenance, ReplottingASynthesizedRunDrawsTheFigureRunDrew) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "synth";
  ASSERT_EQ(RunVtolsim("run " + ScenePath("run11-high50.toml") + " --schedule synthesized --out " +
                       dir.string())
                .exit_code,
            0);
  const auto summary = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  EXPECT_EQ(summary["provenance"]["schedule_flown"]["label"], "nominal (synthesized)");
  const std::string drawn = ReadFile(dir / "altitude.svg");
  EXPECT_NE(drawn.find("nominal (synthesized)"), std::string::npos);
  const auto r = RunVtolsim("plot " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(dir / "altitude.svg"), drawn);
}

}  // namespace
}  // namespace vtol::test
