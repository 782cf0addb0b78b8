#include "cli/renderer_process.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "base/executables.h"
#include "base/input_error.h"
#include "base/output_errors.h"
#include "base/temporaries.h"
#include "cli/commands.h"
#include "cli/common.h"

extern char** environ;  // POSIX: the process environment, passed on to the renderer

namespace vtol::cli {

std::filesystem::path RendererPath() {
  return base::SiblingExecutable("vtolsim-render");
}

int ExecRenderer(int argc, char** argv) {
  const std::string path = RendererPath().string();
  std::vector<char*> args(argv, argv + argc);
  args[0] = const_cast<char*>(path.c_str());
  args.push_back(nullptr);
  execv(path.c_str(), args.data());
  PrintError(fmt::format("cannot start the renderer {} ({}); it is built with VTOL_BUILD_RENDER=ON",
                         path, std::strerror(errno)));
  return kExitBadInput;
}

void RenderStagedRun(const std::filesystem::path& run_dir, const std::filesystem::path& video,
                     const std::vector<std::string>& options) {
  const std::string path = RendererPath().string();
  std::vector<std::string> args = {path, "render", run_dir.string(), "--staged-video",
                                   video.string()};
  args.insert(args.end(), options.begin(), options.end());
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attributes;
  base::InitChildSpawnAttributes(&attributes);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, path.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    throw InputError("--video: cannot start the renderer " + path + " (" + std::strerror(error) +
                     ")");
  }
  base::RegisterChild(pid);
  const int status = base::ReapChild(pid);
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOk) return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitBadInput) {
    throw InputError("--video: the renderer refused the run (its message is above)");
  }
  throw base::OutputFailed("--video: the renderer failed (its message is above)");
}

}  // namespace vtol::cli
