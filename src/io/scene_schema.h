// The numeric keys of a scene, once: each key's place in sim::SceneDef and the interval it
// must lie in. The TOML reader (scene_file.cpp), the resolved-scene writer
// (scene_writer.cpp), `vtolsim scene-keys` and ValidateScene all read this one list; the
// defaults are sim::SceneDef's own (sim/scene.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/range.h"
#include "sim/scene.h"

namespace vtol::io {

using base::Range;

struct SceneNumber {
  std::string_view section;  // "initial", "wind", "turbulence", ..., "sim"
  std::string_view key;      // "mass_factor"
  Range range;
  // The value in a scene: exactly one of the two is set. Optional keys (the overrides of
  // Table 2's weights) have no default of their own.
  double* (*value)(sim::SceneDef&) = nullptr;
  std::optional<double>* (*optional)(sim::SceneDef&) = nullptr;
  bool whole = false;  // a whole number (the seeds)

  std::string Name() const;  // "initial.mass_factor"
  std::optional<double> Get(const sim::SceneDef& scene) const;
};

// Every real-valued key of the scene sections, in file order ([expect] is not a setting).
const std::vector<SceneNumber>& SceneNumbers();

// The numeric keys of each [[gust]] (docs/SCENES.md), and their ranges; a gust's key is
// "gust.N.key", N from 1.
struct GustNumber {
  std::string_view key;
  Range range;
};
const std::vector<GustNumber>& GustNumbers();

// N of a gust's key, "gust.N.key" (N from 1, at most 6 digits), or 0.
std::size_t GustNumberOf(std::string_view key);

// Whether `name` is a numeric scene key: one of SceneNumbers(), or a gust's ("gust.2.length_m").
bool IsNumericSceneKey(std::string_view name);

// The largest seed: every whole number up to it a double holds exactly.
inline constexpr double kMaxSeed = 9007199254740991.0;  // 2^53 - 1

// What makes a scene unflyable beyond one key's range: a nominal that admits no path, or
// more steps than a run may log. `keys` are the keys at fault; the message is
// "'<keys>': <reason>".
struct SceneProblem {
  std::vector<std::string> keys;
  std::string reason;
};
std::optional<SceneProblem> FindConsistencyProblem(const sim::SceneDef& scene);

// The whole check of a scene, however it was made (a file, a command line, a program):
// every numeric key finite and in its range, then FindConsistencyProblem. Throws InputError
// naming `origin` and the keys.
void ValidateScene(const sim::SceneDef& scene, const std::string& origin);

}  // namespace vtol::io
