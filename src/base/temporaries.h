// Temporaries and what happens to them when vtolsim is stopped.
//
// Every output is written under a temporary name beside its target (same file system, so
// the final rename is atomic): ".NAME.vtolsim-tmp-PID", or ".vtolsim-tmp-PID" inside an
// existing output directory. They are removed
//   - by the code that made them, on success and on any exception;
//   - on SIGINT, SIGTERM or SIGHUP, by a thread that InstallSignalCleanup() starts: it
//     stops the helper programs (ffmpeg, gnuplot), removes every registered temporary and
//     then lets the signal end the process (the shell shows 128 + the signal's number);
//   - after a SIGKILL, by the next vtolsim that writes in the same directory
//     (RemoveStaleTemporaries: only names of this pattern whose PID is no longer alive).
#pragma once

#include <spawn.h>
#include <sys/types.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace vtol::base {

// ".NAME.vtolsim-tmp-PID" for this process; ".vtolsim-tmp-PID" for an empty name.
std::string TemporaryName(std::string_view name);
// The PID in a temporary's name; nullopt when the name is not one of ours.
std::optional<pid_t> TemporaryOwner(std::string_view file_name);
// Removes the temporaries in `dir` (not below it) whose process is gone.
void RemoveStaleTemporaries(const std::filesystem::path& dir);

// What the signal thread removes: a temporary tree (removed whole) or a directory that
// vtolsim created on the way to an output (removed only if still empty).
void RegisterTemporary(const std::filesystem::path& tree);
void RegisterCreatedDirectory(const std::filesystem::path& dir);
void Unregister(const std::filesystem::path& path);
// Helper processes, stopped (SIGTERM) before the temporaries they write into are removed.
void RegisterChild(pid_t pid);
void UnregisterChild(pid_t pid);

// Held across a commit (the renames that put outputs in place), so that a signal waits
// for the commit to finish rather than removing a tree half moved.
std::unique_lock<std::recursive_mutex> HoldOffSignalCleanup();

// Call first in main(), before any thread starts: blocks SIGINT, SIGTERM and SIGHUP in
// every thread and starts the one thread that waits for them.
void InstallSignalCleanup();

// Spawn attributes for a helper program: the signals blocked above unblocked and at their
// defaults, so that ffmpeg or gnuplot can be stopped. Destroy with posix_spawnattr_destroy.
void InitChildSpawnAttributes(posix_spawnattr_t* attributes);

}  // namespace vtol::base
