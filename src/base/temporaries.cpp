#include "base/temporaries.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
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
  sigset_t handled;  // the signals the cleanup thread waits for
};

Registry& TheRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: the signal thread may outlive main()
    sigemptyset(&r->handled);
    return r;
  }();
  return *registry;
}

// Removes `tree`, again while threads still at work put files into it (none can make a
// directory there any more: MakeDirectories waits on the lock the cleanup holds).
void RemoveTree(const fs::path& tree) {
  std::error_code error;
  for (int attempt = 0; attempt < 200 && fs::exists(fs::symlink_status(tree, error)); ++attempt) {
    fs::remove_all(tree, error);
    if (error) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

[[noreturn]] void CleanUpAndDie(int signal_number) {
  Registry& r = TheRegistry();
  r.mutex.lock();  // waits for a commit in progress; never released
  // Helpers get a second to end on SIGTERM (ffmpeg may wait on its input), then SIGKILL:
  // what they write is being removed anyway.
  for (pid_t pid : r.children) ::kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  for (pid_t pid : r.children) {
    while (::waitpid(pid, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  for (const fs::path& tree : r.trees) RemoveTree(tree);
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

// The descriptor still names what is at `path` (no one removed or replaced it meanwhile).
bool SameInode(int fd, const fs::path& path) {
  struct stat held {
  }, now{};
  return ::fstat(fd, &held) == 0 && ::lstat(path.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
         held.st_dev == now.st_dev;
}

void RegisterTemporary(const fs::path& tree) {
  std::lock_guard lock(TheRegistry().mutex);
  TheRegistry().trees.push_back(tree);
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

fs::path FinalPathOf(const fs::path& path) {
  fs::path result;
  std::string dot_marker(1, '.');  // appended: GCC 12 warns falsely on "." + string
  dot_marker += kMarker;
  for (const fs::path& part : path) {
    const std::string name = part.string();
    if (!TemporaryOwner(name)) {
      result /= part;
    } else if (const std::size_t at = name.rfind(dot_marker); at > 1) {
      result /= name.substr(1, at - 1);  // ".NAME.vtolsim-tmp-PID" stands for NAME
    }  // ".vtolsim-tmp-PID" inside the target stands for the target itself
  }
  return result;
}

int CreateLockedTemporary(const fs::path& dir) {
  RegisterTemporary(dir);
  // A sweeper in another process may lock (and remove) the new directory before we do; then
  // the lock we get is on a removed directory, and we make it again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Made under the registry's lock, as MakeDirectories does: a signal's cleanup that
    // removed the directory between this mkdir and the lock below must not see it made again.
    if (std::lock_guard lock(TheRegistry().mutex);
        ::mkdir(dir.c_str(), 0777) != 0 && errno != ENOENT) {
      const int error = errno;
      Unregister(dir);
      throw std::system_error(error, std::generic_category());
    }
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
    }
    if (SameInode(fd, dir)) return fd;
    ::close(fd);
  }
  Unregister(dir);
  throw std::system_error(EAGAIN, std::generic_category());
}

void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code error;
  std::vector<fs::path> candidates;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (TemporaryOwner(it->path().filename().string())) candidates.push_back(it->path());
  }
  for (const fs::path& p : candidates) {
    struct stat s {};
    if (::lstat(p.c_str(), &s) != 0 || !S_ISDIR(s.st_mode) || s.st_uid != ::geteuid()) continue;
    const int fd = ::open(p.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    // Nobody holds it, and it is still the directory we locked.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && SameInode(fd, p)) fs::remove_all(p, error);
    ::close(fd);
  }
}

void MakeDirectories(const fs::path& dir) {
  std::lock_guard lock(TheRegistry().mutex);
  fs::create_directories(dir);
}

int MakeCreatedDirectory(const fs::path& dir) {
  std::lock_guard lock(TheRegistry().mutex);
  TheRegistry().created_dirs.push_back(dir);
  return ::mkdir(dir.c_str(), 0777) == 0 ? 0 : errno;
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

int ReapChild(pid_t pid) {
  siginfo_t exited{};
  while (::waitid(P_PID, static_cast<id_t>(pid), &exited, WEXITED | WNOWAIT) < 0 &&
         errno == EINTR) {
  }
  {
    std::lock_guard lock(TheRegistry().mutex);
    auto& c = TheRegistry().children;
    c.erase(std::remove(c.begin(), c.end(), pid), c.end());
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::unique_lock<std::recursive_mutex> HoldOffSignalCleanup() {
  return std::unique_lock(TheRegistry().mutex);
}

void InstallSignalCleanup() {
  sigset_t& set = TheRegistry().handled;
  for (int s : kCleanupSignals) {
    struct sigaction current {};
    // An ignored signal (nohup's SIGHUP, a background job's SIGINT) is left ignored: blocked,
    // it would be queued and taken by sigwait.
    if (::sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    sigaddset(&set, s);
  }
  ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int signal_number = 0;
    while (::sigwait(&set, &signal_number) != 0) {
    }
    CleanUpAndDie(signal_number);
  }).detach();
}

void WaitForSignalCleanup() {
  std::lock_guard lock(TheRegistry().mutex);
}

void InitChildSpawnAttributes(posix_spawnattr_t* attributes) {
  posix_spawnattr_init(attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(attributes, &none);
  posix_spawnattr_setsigdefault(attributes, &TheRegistry().handled);
  posix_spawnattr_setflags(attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
}

}  // namespace vtol::base
