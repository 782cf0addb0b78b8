// The scene's numeric keys are listed once (io/scene_schema.h): the reader, the writer, the
// defaults and ValidateScene agree with each other.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "io/scene_file.h"
#include "io/scene_schema.h"

namespace vtol {
namespace {

std::string ValidationMessage(const sim::SceneDef& scene) {
  try {
    io::ValidateScene(scene, "made.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneSchema, TheDefaultSceneIsValidAndAnEmptyFileReadsAsIt) {
  EXPECT_EQ(ValidationMessage(sim::SceneDef{}), "");
  const sim::SceneDef empty = io::ParseScene("", "empty.toml");
  const sim::SceneDef defaults;
  for (const io::SceneNumber& k : io::SceneNumbers()) {
    EXPECT_EQ(k.Get(empty), k.Get(defaults)) << k.Name();
  }
}

TEST(SceneSchema, EveryKeyIsCheckedOnAProgrammaticSceneAsInAFile) {
  for (const io::SceneNumber& k : io::SceneNumbers()) {
    for (const double bad : {k.range.lo - 1, k.range.hi + 1}) {
      sim::SceneDef scene;
      if (k.value) {
        *k.value(scene) = bad;
      } else {
        *k.optional(scene) = bad;
      }
      const std::string named = std::string("'").append(k.Name()).append("' = ");
      EXPECT_NE(ValidationMessage(scene).find(named), std::string::npos)
          << k.Name() << " = " << bad;
    }
  }
  sim::SceneDef scene;
  scene.wind.wx_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ValidationMessage(scene), "made.toml: 'wind.wx_mps' must be finite");
}

TEST(SceneSchema, ValuesInRangeThatAdmitNoPathAreRefused) {
  sim::SceneDef scene;
  scene.nominal.hold_s = 60;
  scene.nominal.flare_end_h_m = 5;
  EXPECT_NE(ValidationMessage(scene).find("the hold and the shortest final deceleration need"),
            std::string::npos);
  sim::SceneDef tiny_step;
  tiny_step.sim.dt_s = 1e-5;
  tiny_step.sim.max_time_s = 3600;
  EXPECT_NE(ValidationMessage(tiny_step).find("'sim.dt_s, sim.max_time_s': max_time_s / dt_s"),
            std::string::npos)
      << ValidationMessage(tiny_step);
}

}  // namespace
}  // namespace vtol
