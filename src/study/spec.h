// A study spec (a TOML file): the base scene, and either a grid of values for some keys
// (their cartesian product), or `runs` Monte Carlo cases with a seed and a distribution per
// key, or both (`runs` cases at every grid point). docs/STUDIES.md describes the format.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "study/distribution.h"

namespace vtol::study {

struct VariedKey {
  std::string key;  // a scene key, "initial.altitude_offset_m"
  Distribution distribution;
};

struct GridKey {
  std::string key;
  std::vector<double> values;
};

struct StudySpec {
  std::filesystem::path path;  // the spec file
  std::filesystem::path base;  // the base scene, relative paths resolved from the spec's folder
  std::optional<std::uint64_t> runs;  // Monte Carlo cases per grid point
  std::uint64_t seed = 0;
  std::vector<VariedKey> vary;   // in key order
  std::vector<GridKey> grid;     // in key order; the last varies fastest
  double envelope_step_m = 250;  // [envelope] step_m: spacing of envelope.csv's range stations
};

// Reads and checks a spec: every key a numeric scene key (io/scene_schema.h), varied at
// most once, every distribution drawable, a grid's values finite. Throws InputError naming
// the file, the line and the key.
StudySpec LoadStudySpec(const std::filesystem::path& path);
// The same, of a spec's text (read from `path`, which names it in errors and resolves base).
StudySpec ParseStudySpec(std::string_view text, const std::filesystem::path& path);

// How many cases the spec makes: the grid's points times `runs` (each factor 1 if absent).
std::uint64_t CaseCount(const StudySpec& spec);

// Case i's value of each grid key (in spec order), then of each varied key: a function of
// (spec, i) alone.
struct CaseValue {
  std::string key;
  double value = 0;
};
std::vector<CaseValue> CaseValues(const StudySpec& spec, std::uint64_t case_index);

// The same as --set settings ("key=value", shortest round-trip: read back, the same double).
std::vector<std::string> CaseSettings(const std::vector<CaseValue>& values);

}  // namespace vtol::study
