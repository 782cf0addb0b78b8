// Shared test fixtures: the model loaded from the repository's tables, scenes by name,
// and running the vtolsim executable.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::test {

std::filesystem::path DataDir();
std::string ScenePath(const std::string& file_name);  // scenes/FILE under DataDir()
const sim::SimModel& Model();  // loaded once per test binary, shared read-only
sim::SceneDef LoadSceneNamed(const std::string& file_name);  // from scenes/

// A schedule that commands constant velocities (zero gains) from x = x_m onward, so a
// simulation started on it starts in trim at that velocity.
sim::SimModel ModelWithConstantCommand(double vx_mps, double vz_mps, double z_m);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs `vtolsim ARGS` through the shell, with stdin closed; `shell_prefix` goes before the
// command (e.g. "cd DIR && HOME=H ").
CommandResult RunVtolsim(const std::string& args, const std::string& shell_prefix = "");

// A fresh empty directory under the test temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The message of the InputError `read` throws, or "" when it throws none.
template <typename F>
std::string InputErrorOf(F read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
// The same for a scene read from `text` (named s.toml) with --set `settings`.
std::string SceneErrorOf(const std::string& text, const std::vector<std::string>& settings = {});

std::string ReadFile(const std::filesystem::path& path);
// Column `name` of a CSV file as numbers, its empty fields left out (read with the project's
// one CSV reader, base/csv.h).
std::vector<double> CsvColumn(const std::filesystem::path& csv, const std::string& name);
void WriteFile(const std::filesystem::path& path, const std::string& text);

// The lines of `text`, and how many times `what` occurs in it (overlapping ones too).
std::vector<std::string> Lines(const std::string& text);
std::size_t Count(const std::string& text, const std::string& what);

}  // namespace vtol::test
