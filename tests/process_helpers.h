// Test helpers shared by the simulation's and the renderer's tests (header-only, so that
// the renderer's test binary needs nothing of the simulation): a small tmpfs to fill or make
// read-only, vtolsim started in the background to be signalled, and a directory tree read
// whole to compare before and after.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace vtol::testing_support {

// A tmpfs of `size` mounted on `dir` (created), unmounted when destroyed. Mounting needs
// root (CI runs as root); `mounted()` is false elsewhere and the test skips with `why()`.
class ScopedTmpfs {
 public:
  ScopedTmpfs(std::filesystem::path dir, const std::string& size) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
    const std::string options = "size=" + size + ",mode=0755";
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0) {
      mounted_ = true;
    } else {
      why_ = "cannot mount a tmpfs here (" + std::string(std::strerror(errno)) +
             "): this test needs root, as CI has";
    }
  }
  ~ScopedTmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  ScopedTmpfs(const ScopedTmpfs&) = delete;
  ScopedTmpfs& operator=(const ScopedTmpfs&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  bool MakeReadOnly() {
    return ::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string why_;
};

// Every file below `root` (hidden ones too) with its content, and every directory as "/":
// equal before and after means nothing was changed, added or removed.
inline std::map<std::string, std::string> Tree(const std::filesystem::path& root) {
  std::map<std::string, std::string> tree;
  if (!std::filesystem::exists(root)) return tree;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string rel = e.path().lexically_relative(root).string();
    if (e.is_directory()) {
      tree[rel] = "/";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      tree[rel] = text.str();
    }
  }
  return tree;
}

// What differs from `before` to `after`, one "added", "removed" or "changed" path a line;
// empty when nothing does (for EXPECT_EQ(..., ""), which then names what changed).
inline std::string TreeChanges(const std::map<std::string, std::string>& before,
                               const std::map<std::string, std::string>& after) {
  std::string changes;
  for (const auto& [path, content] : before) {
    const auto now = after.find(path);
    if (now == after.end()) {
      changes += "removed " + path + "\n";
    } else if (now->second != content) {
      changes += "changed " + path + "\n";
    }
  }
  for (const auto& entry : after) {
    if (!before.count(entry.first)) changes += "added " + entry.first + "\n";
  }
  return changes;
}

// `exe args...` in the background, in `dir`, output to /dev/null; returns its PID.
inline pid_t Start(const std::string& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits until `ready()` or `seconds` have passed; true when ready.
template <typename Ready>
bool WaitFor(Ready ready, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return ready();
}

// The entries of `dir` whose names hold "vtolsim-tmp": temporaries left behind.
inline std::vector<std::string> Temporaries(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find("vtolsim-tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

// The wait status of `pid`, after it ends.
inline int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace vtol::testing_support
