// A vehicle is a file (vehicles/*.toml), not code: the scene names it and sets its numbers;
// a second vehicle flies with its own limits and nothing else changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "helpers.h"
#include "io/scene_file.h"
#include "io/scene_schema.h"
#include "io/scene_writer.h"
#include "io/vehicle_file.h"
#include "sim/run.h"
#include "sim/vehicle_keys.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

fs::path WideCollective() {
  return DataDir() / "tests" / "data" / "vehicles" / "yhc-1a-wide-collective.toml";
}

// The first step whose collective command the default travel clips at its floor.
std::size_t FirstStepOnTheFloor(const sim::RunResult& r, double floor_cm) {
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    if (r.log[i].dc_cm <= floor_cm) return i;
  }
  return r.log.size();
}

TEST(Vehicle, TheDefaultFileHoldsTableB1AndFigure4) {
  const sim::SimModel& m = Model();
  EXPECT_EQ(m.vehicle_name, "YHC-1A");
  EXPECT_TRUE(m.has_stored_guidance);
  // Every number of the list is in the file (the reader requires each).
  for (const sim::VehicleNumber& k : sim::VehicleNumbers()) {
    EXPECT_TRUE(k.range.Contains(k.Get(m))) << k.Name();
  }
  EXPECT_EQ(m.files.front().filename(), "yhc-1a.toml");
}

TEST(Vehicle, ASecondVehicleThatOnlyWidensTheCollectiveChangesRun24AsItsLimitPredicts) {
  const sim::SceneDef run24 = LoadSceneNamed("run24-updraft5.toml");
  const sim::SimModel wide = io::LoadVehicle(WideCollective());
  const sim::RunResult narrow_run = sim::RunScene(Model(), run24);
  const sim::RunResult wide_run = sim::RunScene(wide, run24);
  // With the report's travel the collective sits on its 0 cm floor for over a minute ...
  EXPECT_GT(narrow_run.limits.collective_min_s, 60);
  // ... and the same flight, step for step, until the first step it is clipped there.
  const std::size_t first = FirstStepOnTheFloor(narrow_run, Model().vehicle.dc_min_cm);
  ASSERT_LT(first, narrow_run.log.size());
  ASSERT_GT(first, 100u);
  for (std::size_t i = 0; i < first; ++i) {
    ASSERT_EQ(wide_run.log[i].x_m, narrow_run.log[i].x_m) << i;
    ASSERT_EQ(wide_run.log[i].h_m, narrow_run.log[i].h_m) << i;
    ASSERT_EQ(wide_run.log[i].dc_cm, narrow_run.log[i].dc_cm) << i;
  }
  // The wider travel lets the collective below 0 cm, down to its own floor and no further.
  double lowest = 1e9;
  for (const sim::LogRow& row : wide_run.log) lowest = std::min(lowest, row.dc_cm);
  EXPECT_EQ(lowest, wide.vehicle.dc_min_cm);
  EXPECT_GT(wide_run.limits.collective_min_s, 0);
  EXPECT_LT(wide_run.limits.collective_min_s, narrow_run.limits.collective_min_s);
  // With more authority the updraft is fought harder: the terminal altitude error shrinks.
  EXPECT_LT(std::abs(wide_run.terminal.errors.dh_m), std::abs(narrow_run.terminal.errors.dh_m));
}

TEST(Vehicle, ARunThatNeverReachesTheTravelIsTheSameOnBothVehicles) {
  const sim::SceneDef run10 = LoadSceneNamed("run10-nominal.toml");
  const sim::RunResult a = sim::RunScene(Model(), run10);
  const sim::RunResult b = sim::RunScene(io::LoadVehicle(WideCollective()), run10);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    ASSERT_EQ(a.log[i].h_m, b.log[i].h_m) << i;
    ASSERT_EQ(a.log[i].dc_cm, b.log[i].dc_cm) << i;
  }
}

TEST(Vehicle, ASceneSetsTheVehiclesNumbersAsKeys) {
  const sim::SceneDef scene =
      io::ParseScene("[vehicle.fcs]\nk_vz = -4.0\n", "s.toml", {"vehicle.mass.operating_kg=6500"});
  EXPECT_EQ(scene.vehicle.file, "yhc-1a");
  EXPECT_EQ(scene.vehicle.Get("fcs.k_vz"), -4.0);
  EXPECT_EQ(scene.vehicle.Get("mass.operating_kg"), 6500);
  EXPECT_FALSE(scene.vehicle.Get("fcs.k_vx"));
  const sim::SimModel m = sim::WithVehicleSettings(Model(), scene.vehicle);
  EXPECT_EQ(m.gains.k_vz_cm_s_per_m, -4.0);
  EXPECT_EQ(m.vehicle.mass_kg, 6500);
  EXPECT_EQ(m.gains.k_vx_rad_s_per_m, Model().gains.k_vx_rad_s_per_m);
  // The landing criteria follow the mass: a heavier aircraft's drop loads are larger.
  EXPECT_GT(m.landing.limit_load_N, Model().landing.limit_load_N);
  // Each is a scene key a sweep can vary.
  EXPECT_TRUE(io::IsNumericSceneKey("vehicle.fcs.k_vz"));
  EXPECT_TRUE(io::IsNumericSceneKey("vehicle.touchdown.max_pitch_deg"));
}

TEST(Vehicle, TheSettingsFlyAndTheResolvedSceneKeepsThem) {
  sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  scene.vehicle.Set("fcs.k_vz", -2.0);
  const sim::RunResult base = sim::RunScene(Model(), LoadSceneNamed("run11-high50.toml"));
  const sim::RunResult softer = sim::RunScene(Model(), scene);
  EXPECT_NE(softer.terminal.errors.dh_m, base.terminal.errors.dh_m);
  // Written back, every vehicle number is there, the setting among them, and reads back.
  const std::string text = io::FormatResolvedScene(scene, Model());
  EXPECT_NE(text.find("[vehicle.fcs]"), std::string::npos);
  EXPECT_NE(text.find("k_vz = -2\n"), std::string::npos);
  const sim::SceneDef back = io::ParseScene(text, "back.toml");
  EXPECT_EQ(back.vehicle.Get("fcs.k_vz"), -2.0);
  EXPECT_EQ(sim::RunScene(Model(), back).terminal.errors.dh_m, softer.terminal.errors.dh_m);
}

TEST(Vehicle, BadSettingsAreRefusedWithTheirKeys) {
  EXPECT_NE(SceneErrorOf("[vehicle.fcs]\nk_vz = 3\n")
                .find("s.toml:2: 'vehicle.fcs.k_vz' must "
                      "lie in [-10000, 0)"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[vehicle.fcs]\nk_vv = 3\n").find("s.toml:2: 'vehicle.fcs.k_vv' unknown"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[vehicle.rotor]\nradius = 3\n").find("'vehicle.rotor' unknown"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("", {"vehicle.gear.z_m=-1"}).find("--set vehicle.gear.z_m=-1: "),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("", {"vehicle.gear.z_m.x=1"}).find("is not a scene key"),
            std::string::npos);
  // Each in range, together unflyable: refused when the vehicle is known.
  sim::VehicleSettings s;
  s.Set("controls.collective_min_cm", 20);
  s.Set("controls.collective_max_cm", 10);
  const std::string e = InputErrorOf([&] { sim::WithVehicleSettings(Model(), s); });
  EXPECT_NE(e.find("'vehicle.controls.collective_min_cm', 'vehicle.controls.collective_max_cm': "
                   "the collective's max travel must exceed its min"),
            std::string::npos)
      << e;
}

TEST(Vehicle, AScenesVehicleFileIsFoundFromTheScenesFolder) {
  TempDir dir;
  fs::create_directories(dir.path() / "scenes");
  const fs::path scene_file = dir.path() / "scenes" / "s.toml";
  std::ofstream(scene_file) << "[vehicle]\nfile = \"../v/other.toml\"\n";
  const sim::SceneDef scene = io::LoadScene(scene_file);
  EXPECT_EQ(fs::path(scene.vehicle.file), (dir.path() / "v" / "other.toml").lexically_normal());
  EXPECT_EQ(io::VehiclePath(DataDir(), "yhc-1a"), DataDir() / "vehicles" / "yhc-1a.toml");
  EXPECT_EQ(io::VehiclePath(DataDir(), scene.vehicle.file), fs::path(scene.vehicle.file));
}

TEST(Vehicle, AVehicleWithoutStoredGuidanceFliesTheSynthesizedScheduleOnly) {
  TempDir dir;
  std::string text = ReadFile(DataDir() / "vehicles" / "yhc-1a.toml");
  text.replace(text.find("stored_guidance ="),
               text.find('\n', text.find("stored_guidance =")) - text.find("stored_guidance ="),
               "");
  text.replace(text.find("folder = \"../tables\""), 20,
               "folder = \"" + (DataDir() / "tables").string() + "\"");
  std::ofstream(dir.path() / "v.toml") << text;
  const sim::SimModel m = io::LoadVehicle(dir.path() / "v.toml");
  EXPECT_FALSE(m.has_stored_guidance);
  const std::string e =
      InputErrorOf([&] { sim::RunScene(m, LoadSceneNamed("run10-nominal.toml")); });
  EXPECT_NE(e.find("has no stored guidance"), std::string::npos) << e;
  sim::SceneDef synthesized = LoadSceneNamed("run10-nominal.toml");
  synthesized.guidance.schedule = sim::SceneDef::Guidance::Schedule::kSynthesized;
  EXPECT_EQ(sim::RunScene(m, synthesized).status, sim::RunStatus::kReachedStop);
}

}  // namespace
}  // namespace vtol::test
