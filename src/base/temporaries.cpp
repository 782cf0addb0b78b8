#include "base/temporaries.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <thread>
#include <vector>

namespace vtol::base {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMarker = "vtolsim-tmp-";
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

// The one registry of the process: what a signal must clean up.
struct Registry {
  std::recursive_mutex mutex;
  std::vector<fs::path> trees;
  std::vector<fs::path> created_dirs;  // in creation order; removed in reverse
  std::vector<pid_t> children;
};

Registry& TheRegistry() {
  static Registry* registry = new Registry;  // never destroyed: the signal thread outlives main
  return *registry;
}

sigset_t CleanupSignalSet() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kCleanupSignals) sigaddset(&set, s);
  return set;
}

bool ProcessAlive(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

[[noreturn]] void CleanUpAndDie(int signal_number) {
  Registry& r = TheRegistry();
  r.mutex.lock();  // waits for a commit in progress; never released
  for (pid_t pid : r.children) ::kill(pid, SIGTERM);
  for (pid_t pid : r.children) ::waitpid(pid, nullptr, 0);
  std::error_code ignored;
  for (const fs::path& tree : r.trees) fs::remove_all(tree, ignored);
  for (auto it = r.created_dirs.rbegin(); it != r.created_dirs.rend(); ++it) {
    ::rmdir(it->c_str());  // fails, as it should, if anything is in it
  }
  // Die by the signal itself, so that a calling shell sees it (status 128 + N) and stops.
  ::signal(signal_number, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal_number);
  ::pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  ::raise(signal_number);
  ::_exit(128 + signal_number);
}

void Erase(std::vector<fs::path>& paths, const fs::path& path) {
  paths.erase(std::remove(paths.begin(), paths.end(), path), paths.end());
}

}  // namespace

std::string TemporaryName(std::string_view name) {
  std::string result(1, '.');
  if (!name.empty()) (result += name) += '.';
  return (result += kMarker) += std::to_string(::getpid());
}

std::optional<pid_t> TemporaryOwner(std::string_view file_name) {
  if (file_name.empty() || file_name.front() != '.') return std::nullopt;
  const std::size_t at = file_name.rfind(kMarker);
  if (at == std::string_view::npos || (at != 1 && file_name[at - 1] != '.')) return std::nullopt;
  const std::string_view digits = file_name.substr(at + kMarker.size());
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  pid_t pid = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    pid = pid * 10 + (c - '0');
  }
  return pid > 0 ? std::optional<pid_t>(pid) : std::nullopt;
}

void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code error;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::optional<pid_t> owner = TemporaryOwner(it->path().filename().string());
    if (owner && *owner != ::getpid() && !ProcessAlive(*owner)) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, error);
}

void RegisterTemporary(const fs::path& tree) {
  std::lock_guard lock(TheRegistry().mutex);
  TheRegistry().trees.push_back(tree);
}

void RegisterCreatedDirectory(const fs::path& dir) {
  std::lock_guard lock(TheRegistry().mutex);
  TheRegistry().created_dirs.push_back(dir);
}

void Unregister(const fs::path& path) {
  std::lock_guard lock(TheRegistry().mutex);
  Erase(TheRegistry().trees, path);
  Erase(TheRegistry().created_dirs, path);
}

void RegisterChild(pid_t pid) {
  std::lock_guard lock(TheRegistry().mutex);
  TheRegistry().children.push_back(pid);
}

void UnregisterChild(pid_t pid) {
  std::lock_guard lock(TheRegistry().mutex);
  auto& c = TheRegistry().children;
  c.erase(std::remove(c.begin(), c.end(), pid), c.end());
}

std::unique_lock<std::recursive_mutex> HoldOffSignalCleanup() {
  return std::unique_lock(TheRegistry().mutex);
}

void InstallSignalCleanup() {
  const sigset_t set = CleanupSignalSet();
  ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int signal_number = 0;
    while (::sigwait(&set, &signal_number) != 0) {
    }
    CleanUpAndDie(signal_number);
  }).detach();
}

void InitChildSpawnAttributes(posix_spawnattr_t* attributes) {
  posix_spawnattr_init(attributes);
  sigset_t none;
  sigemptyset(&none);
  const sigset_t defaults = CleanupSignalSet();
  posix_spawnattr_setsigmask(attributes, &none);
  posix_spawnattr_setsigdefault(attributes, &defaults);
  posix_spawnattr_setflags(attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
}

}  // namespace vtol::base
