// Options and steps that several subcommands share.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::cli {

// Overrides of a scene's settings from the command line.
struct SceneOverrides {
  std::string trim_velocity;  // "", "inertial" or "air"
  std::string model;          // "", "rigid", "point-mass" or "point-mass-lag"
  std::optional<double> lag_s;
  std::optional<double> dt_s;
  std::string schedule;  // "", "table3" or "synthesized"
  std::string stop;      // "", "start-flare" or "touchdown"
  // with_model: also offer --model (commands that fly every model leave it out).
  void AddTo(CLI::App* cmd, bool with_model = true);
  void ApplyTo(sim::SceneDef& scene) const;  // throws InputError on a bad value
};

// --data DIR: where tables/ (and scenes/) are found.
struct DataOption {
  std::string dir;
  void AddTo(CLI::App* cmd);
  std::filesystem::path Resolve() const;
};

// Runs `body`, mapping InputError to exit code 2 and other exceptions to 1, with the
// message on stderr.
int Guarded(const std::function<int()>& body);

}  // namespace vtol::cli
