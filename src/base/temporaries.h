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
//     (RemoveStaleTemporaries). Each temporary is a directory its process holds an flock on
//     for as long as it lives, so "stale" means "nobody holds its lock": right across PID
//     namespaces and PID reuse, where a PID says nothing (on NFS an flock is seen only by
//     the host that took it).
// Signals that were ignored when vtolsim started (nohup, a background job's SIGINT) stay
// ignored, for vtolsim and for the programs it starts.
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
// Where a path inside a temporary will end up, for messages: ".r.vtolsim-tmp-7/log.csv"
// -> "r/log.csv", "r/.vtolsim-tmp-7/a.png" -> "r/a.png"; other paths unchanged.
std::filesystem::path FinalPathOf(const std::filesystem::path& path);
// Creates the temporary directory `dir` and returns a descriptor holding an exclusive
// flock on it, for the caller to keep open while the temporary exists. Registers `dir` for
// the signal cleanup first. Throws std::system_error.
int CreateLockedTemporary(const std::filesystem::path& dir);
// Removes the temporaries in `dir` (not below it) that are ours (same user) and that no
// process holds locked.
void RemoveStaleTemporaries(const std::filesystem::path& dir);
// create_directories under the registry's lock: once a signal's cleanup has begun, no
// thread can make a temporary's directories again (the call blocks until the process ends).
void MakeDirectories(const std::filesystem::path& dir);

// Makes one directory on the way to an output (mkdir, its parent existing) and registers it
// for what the signal thread removes besides the temporaries (only if still empty), both
// under the registry's lock: once a cleanup has begun, none is made after it. 0, or the
// mkdir's errno (the directory stays registered: the caller's cleanup unregisters it).
int MakeCreatedDirectory(const std::filesystem::path& dir);
void Unregister(const std::filesystem::path& path);
// Helper processes, stopped (SIGTERM) before the temporaries they write into are removed.
void RegisterChild(pid_t pid);
// Waits for a registered child to end and reaps it; its wait status. It is unregistered
// after it has exited but before it is reaped, so that a signal's cleanup never signals a
// PID that has been reused.
int ReapChild(pid_t pid);

// Held across a commit (the renames that put outputs in place), so that a signal waits
// for the commit to finish rather than removing a tree half moved.
std::unique_lock<std::recursive_mutex> HoldOffSignalCleanup();

// Call first in main(), before any thread starts: blocks SIGINT, SIGTERM and SIGHUP (those
// not ignored) in every thread and starts the one thread that waits for them.
void InstallSignalCleanup();
// Call last in main(): returns at once, unless a signal's cleanup is under way, which then
// ends the process by the signal (so a failing write it caused cannot exit with code 1).
void WaitForSignalCleanup();

// Spawn attributes for a helper program: the signals blocked above unblocked and at their
// defaults (ignored ones stay ignored), so that ffmpeg or gnuplot can be stopped. Destroy with
// posix_spawnattr_destroy.
void InitChildSpawnAttributes(posix_spawnattr_t* attributes);

}  // namespace vtol::base
