// Options and steps that several subcommands share.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/output_set.h"
#include "io/scene_file.h"
#include "sim/model.h"
#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::cli {

// Overrides of a scene's settings from the command line. Each is a setting of the scene
// file's key, read with the file (io::LoadSceneWith's settings): one check for a key however it
// is given, its range and the limits of the scene as a whole (sim::kMaxLogRows) included, and
// a refusal names the option.
struct SceneOverrides {
  std::vector<std::string> settings;  // --set KEY=VALUE
  std::string trim_velocity;          // aero.trim_velocity: "", "inertial" or "air"
  std::string model;                  // sim.model: "", "rigid", "point-mass" or "point-mass-lag"
  std::optional<double> lag_s;        // sim.lag_time_constant_s
  std::optional<double> dt_s;         // sim.dt_s
  std::string schedule;               // guidance.schedule: "", "table3" or "synthesized"
  std::string stop;                   // sim.stop: "", "start-flare" or "touchdown"
  // with_model: also offer --model (commands that fly every model leave it out).
  void AddTo(CLI::App* cmd, bool with_model = true);
  // The --set settings, then the options' own: an option wins over a --set of its key, as
  // a later --set wins over an earlier one.
  std::vector<io::SceneSetting> Settings() const;
};

// --jobs N, -j N: parallel runs, 1 to kMaxJobs; left out, one per core.
struct JobsOption {
  static constexpr int kMaxJobs = 1024;  // more is a typo: a study batches 4 cases a job
  int count = 0;                         // 0: not given, one per core (sim/batch.h)
  void AddTo(CLI::App* cmd);
};

// --data DIR: where tables/ (and scenes/) are found.
struct DataOption {
  std::string dir;
  void AddTo(CLI::App* cmd);
  std::filesystem::path Resolve() const;
};

// --force, on every command that writes (base/output_set.h: replace a same-named file
// vtolsim did not write; never deletes one).
struct OutputOptions {
  bool force = false;
  void AddTo(CLI::App* cmd);
  base::OutputPolicy policy() const { return {force}; }
};

// A file output (--json FILE, --video FILE): part of `set` when it lies inside the set's
// directory (so it appears and is replaced with the set), else an output of its own. Both
// are checked on construction, before any work.
class FileTarget {
 public:
  FileTarget(const std::filesystem::path& file, base::OutputSet* set, base::OutputPolicy policy);
  const std::filesystem::path& path() const { return path_; }  // write here
  void Check() const;  // a file of its own checked again (OutputSet::CheckStaged)
  void Commit();       // a file of its own; a file in the set is committed with the set

 private:
  std::optional<base::FileOutput> own_;
  std::filesystem::path path_;
};

// --json FILE of a command that writes nothing else: checked when the command starts,
// written and put in place by Write.
class JsonFile {
 public:
  JsonFile(const std::string& path, base::OutputPolicy policy);  // empty path: no file
  void Write(const nlohmann::json& j);  // prints "wrote FILE"; nothing without a path

 private:
  std::string path_;
  std::optional<FileTarget> out_;
};

// `prefix` + the scene's name ("runs/" + name), when the name is one safe path component;
// else InputError naming the scene file (a name is a label: "..", "", "a/b" are refused).
std::filesystem::path DefaultOutputDir(const std::string& prefix, const sim::SceneDef& scene,
                                       const std::filesystem::path& scene_file);

// The exit code of runs that ended so: kExitFailure if any failed, else kExitNotLanded if
// any touchdown was hard or a crash, else kExitOk.
int ExitCodeOf(const std::vector<sim::RunStatus>& statuses);

// The check of every floating-point option, which RunApp gives each of them: the value is a
// finite number. NaN passes every range check (each comparison with it is false), and an
// infinity or a NaN reaches arithmetic that does not expect it (a step count, a grid).
CLI::Validator FiniteNumber();

// The one way an error reaches stderr, whichever command (or program: vtolsim-render too)
// reports it and whatever its exit code: kErrorPrefix, then the message, on a line of its own.
inline constexpr std::string_view kErrorPrefix = "vtolsim: error: ";
void PrintError(std::string_view message);

// Runs `body`, mapping InputError and base::OutputRefused to exit code 2 and other
// exceptions to 1, with the message on stderr (PrintError).
int Guarded(const std::function<int()>& body);

}  // namespace vtol::cli
