#include "base/output_set.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <iostream>
#include <system_error>

#include "base/checked_file.h"
#include "base/output_errors.h"
#include "base/protected_paths.h"
#include "base/temporaries.h"
#include "base/version.h"

namespace vtol::base {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Refuse(const std::string& message) {
  throw OutputRefused(message);
}
[[noreturn]] void Fail(const std::string& what, const fs::path& path, int error) {
  throw OutputFailed("cannot " + what + " " + Quoted(path) + ": " + SystemMessage(error));
}

fs::path Resolved(const fs::path& p) {
  std::error_code error;
  fs::path r = fs::weakly_canonical(fs::absolute(p, error), error);
  if (error) r = fs::absolute(p).lexically_normal();
  if (!r.has_filename() && r != r.root_path()) r = r.parent_path();  // "a/b/" -> "a/b"
  return r;
}

void CheckWritable(const fs::path& dir, const fs::path& as_given) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    Refuse("cannot write into " + Quoted(as_given) + ": " + SystemMessage(errno));
  }
}

// A relative path inside the set: no "..", not absolute, not the manifest.
std::string CheckedRelative(const std::string& relative) {
  if (!IsOutputPath(relative)) {
    Refuse("'" + relative + "' cannot be an output file: " +
           (fs::path(relative).filename() == kManifestName ? "it is vtolsim's manifest"
                                                           : "not a plain relative path"));
  }
  return relative;
}

// Holds an exclusive flock on a directory, retried until the path still names the locked
// directory (another vtolsim may have swapped it meanwhile).
class DirectoryLock {
 public:
  explicit DirectoryLock(const fs::path& dir) {
    for (;;) {
      fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd_ < 0) Fail("open", dir, errno);
      while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
      struct stat locked {
      }, now{};
      if (::fstat(fd_, &locked) == 0 && ::stat(dir.c_str(), &now) == 0 &&
          locked.st_ino == now.st_ino && locked.st_dev == now.st_dev) {
        return;
      }
      ::close(fd_);
    }
  }
  ~DirectoryLock() { ::close(fd_); }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

// What is below a directory: regular files and directories, relative and '/'-separated,
// sorted; anything else (a symlink, a FIFO, another vtolsim's temporary, which is not
// entered) in `others`.
struct Listing {
  std::vector<std::string> files, dirs, others;
};

Listing ListBelow(const fs::path& root) {
  Listing l;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::file_status s = it->symlink_status();
    const std::string rel = it->path().lexically_relative(root).generic_string();
    if (TemporaryOwner(it->path().filename().string())) {
      it.disable_recursion_pending();
      l.others.push_back(rel);
    } else if (fs::is_regular_file(s)) {
      l.files.push_back(rel);
    } else if (fs::is_directory(s)) {
      l.dirs.push_back(rel);
    } else {
      l.others.push_back(rel);
    }
  }
  std::sort(l.files.begin(), l.files.end());
  return l;
}

// Nothing in `dir` but vtolsim's temporaries.
bool HoldsOnlyTemporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!TemporaryOwner(e.path().filename().string())) return false;
  }
  return true;
}

// Removes the empty directories from `from` up to (not including) `stop`.
void PruneEmptyParents(fs::path from, const fs::path& stop) {
  while (from != stop && from.string().size() > stop.string().size()) {
    if (::rmdir(from.c_str()) != 0) return;
    from = from.parent_path();
  }
}

void MakeParents(const fs::path& file, const fs::path& as_given) {
  try {
    MakeDirectories(file.parent_path());
  } catch (const fs::filesystem_error& e) {
    Fail("create a directory in", as_given, e.code().value());
  }
}

bool Contains(const std::vector<std::string>& sorted, const std::string& s) {
  return std::binary_search(sorted.begin(), sorted.end(), s);
}

}  // namespace

OutputSet::OutputSet(fs::path dir, std::string name, Placement placement, OutputPolicy policy)
    : dir_(dir.empty() ? fs::path(".") : std::move(dir)),
      target_(Resolved(dir_)),
      name_(std::move(name)),
      placement_(placement),
      policy_(policy) {
  try {
    Prepare();
  } catch (...) {
    RemoveCreatedDirectories();  // the destructor does not run for a throwing constructor
    throw;
  }
}

void OutputSet::RemoveCreatedDirectories() {
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) {
    ::rmdir(it->c_str());  // only if still empty
    Unregister(*it);
  }
  created_dirs_.clear();
}

void OutputSet::Prepare() {
  std::error_code error;
  if (placement_ == Placement::kOwnDirectory) {
    if (const auto why = WhyProtected(target_)) {
      Refuse("refusing to write into " + Quoted(dir_) + " as an output directory: " + *why +
             ". vtolsim replaces what it wrote in an output directory, so it never uses '/', "
             "your home directory, or the current directory or one above it; give a new "
             "directory, e.g. --out runs/NAME");
    }
  }
  const fs::file_status status = fs::status(target_, error);
  target_existed_ = fs::exists(status);
  if (target_existed_ && !fs::is_directory(status)) {
    Refuse(Quoted(dir_) +
           " exists and is not a directory; give a directory that is new, empty or written by "
           "vtolsim");
  }
  if (target_existed_) {
    CheckWritable(target_, dir_);
    RemoveStaleTemporaries(target_);
    manifest_ = ReadManifest(target_);
    if (placement_ == Placement::kOwnDirectory && !manifest_ && !HoldsOnlyTemporaries(target_) &&
        !policy_.force) {
      Refuse(Quoted(dir_) + " is not empty and holds no " + kManifestName +
             ", so vtolsim did not write it and will not write into it. Give a new or empty "
             "directory, or add --force to write vtolsim's files into it anyway (--force "
             "replaces files of the same name and never deletes anything vtolsim did not "
             "write)");
    }
  } else if (placement_ == Placement::kIntoDirectory) {
    Refuse("cannot write into " + Quoted(dir_) + ": no such directory");
  } else {
    // The nearest directory that exists must be writable; the ones below it are made now
    // and removed again if this set is never committed.
    fs::path existing = target_.parent_path();
    while (!fs::exists(existing, error) && existing != existing.root_path()) {
      existing = existing.parent_path();
    }
    if (!fs::is_directory(existing, error)) {
      Refuse("cannot write into " + Quoted(dir_) + ": " + Quoted(existing) + " is not a directory");
    }
    CheckWritable(existing, existing);
    std::vector<fs::path> missing;
    for (fs::path p = target_.parent_path(); p != existing; p = p.parent_path()) {
      missing.push_back(p);
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      created_dirs_.push_back(*it);
      if (const int failed = MakeCreatedDirectory(*it); failed != 0) {
        Refuse("cannot create " + Quoted(*it) + ": " + SystemMessage(failed));
      }
    }
  }
  // Staging beside the target lets a new directory appear, or one of only our files be
  // swapped, in one rename; that needs the same file system and the directory's owner.
  struct stat target_stat {
  }, parent_stat{};
  const fs::path parent = target_.parent_path();
  staging_is_sibling_ =
      placement_ == Placement::kOwnDirectory &&
      (!target_existed_ ||
       (::stat(target_.c_str(), &target_stat) == 0 && ::stat(parent.c_str(), &parent_stat) == 0 &&
        target_stat.st_dev == parent_stat.st_dev && target_stat.st_uid == ::geteuid() &&
        ::access(parent.c_str(), W_OK | X_OK) == 0));
  if (staging_is_sibling_) {
    RemoveStaleTemporaries(parent);
    staging_ = parent / TemporaryName(target_.filename().string());
  } else {
    staging_ = target_ / TemporaryName("");
  }
  try {
    staging_lock_ = CreateLockedTemporary(staging_);
  } catch (const std::system_error& e) {
    Refuse("cannot write into " + Quoted(dir_) + ": " + e.code().message() +
           (e.code().value() == EEXIST ? " (this process writes there twice at once)" : ""));
  }
}

OutputSet::~OutputSet() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    RemoveCreatedDirectories();
  }
  if (staging_lock_ >= 0) ::close(staging_lock_);
  Unregister(staging_);
  for (const fs::path& d : created_dirs_) Unregister(d);
}

void OutputSet::CheckTarget(const std::string& relative,
                            const std::optional<Manifest>& manifest) const {
  // Each directory on the way must be a directory (or not exist yet).
  fs::path at = target_;
  const fs::path rel(relative);
  for (auto part = rel.begin(); part != rel.end(); ++part) {
    at /= *part;
    std::error_code error;
    const fs::file_status s = fs::symlink_status(at, error);
    if (!fs::exists(s)) return;
    const bool last = std::next(part) == rel.end();
    if (!last) {
      if (!fs::is_directory(s)) Refuse(Quoted(at) + " is in the way: it is not a directory");
      continue;
    }
    if (fs::is_directory(s)) Refuse(Quoted(at) + " is a directory; vtolsim writes a file there");
    if (!fs::is_regular_file(s)) {
      Refuse(Quoted(at) +
             " is not a regular file (a symbolic link?); vtolsim will not replace it: remove it "
             "or write elsewhere");
    }
    // A file of another vtolsim output here may be replaced too: `plot RUN_DIR` redraws
    // the plots `run` drew.
    if (manifest && manifest->OwnsUnmodified(target_, relative)) return;
    if (policy_.force) return;
    const bool listed = manifest && manifest->OwnerOf(relative);
    Refuse(Quoted(at) +
           (listed ? " was changed since vtolsim wrote it"
                   : " exists and was not written by vtolsim") +
           ". Write elsewhere, move it away, or add --force to replace it");
  }
}

fs::path OutputSet::Stage(const std::string& relative) {
  const std::string rel = CheckedRelative(relative);
  CheckTarget(rel, manifest_);
  const fs::path staged = staging_ / rel;
  MakeParents(staged, dir_);
  return staged;
}

void OutputSet::CheckStaged() const {
  const std::optional<Manifest> manifest =
      fs::exists(target_) ? ReadManifest(target_) : std::nullopt;
  for (const std::string& f : ListBelow(staging_).files) CheckTarget(f, manifest);
}

std::vector<std::string> OutputSet::StagedFiles() const {
  const Listing staged = ListBelow(staging_);
  if (!staged.others.empty()) {
    throw std::logic_error("not a regular file in an output: " + staged.others[0]);
  }
  for (const std::string& f : staged.files) SyncFile(staging_ / f);
  return staged.files;
}

Manifest OutputSet::Updated(const std::optional<Manifest>& old,
                            const std::vector<std::string>& files) const {
  Manifest m = old.value_or(Manifest{});
  OutputRecord& record = m.outputs[name_];
  record = {Invocation(), Version(), UtcNow(), {}};
  for (const std::string& f : files) {
    const std::optional<FileRecord> r = RecordOf(staging_ / f);
    if (!r) Fail("read", staging_ / f, ENOENT);
    record.files[f] = *r;  // a rename keeps the size and mtime
  }
  // A file now in this output leaves the one that had it; files gone from disk are dropped.
  for (auto it = m.outputs.begin(); it != m.outputs.end();) {
    if (it->first != name_) {
      auto& other = it->second.files;
      for (auto f = other.begin(); f != other.end();) {
        const bool moved = record.files.count(f->first) > 0;
        f = moved || !RecordBelow(target_, f->first) ? other.erase(f) : std::next(f);
      }
    }
    it = it->second.files.empty() ? m.outputs.erase(it) : std::next(it);
  }
  return m;
}

std::vector<fs::path> OutputSet::Commit() {
  const std::vector<std::string> files = StagedFiles();
  bool done = false;
  if (staging_is_sibling_ && !fs::exists(target_)) {
    const auto hold = HoldOffSignalCleanup();
    done = CommitNewDirectory(files);
  }
  if (!done) {
    // The directory's lock is waited for before signals are held off: a signal meanwhile
    // still cleans up at once.
    const DirectoryLock lock(target_);
    const auto hold = HoldOffSignalCleanup();
    const std::optional<Manifest> old = ReadManifest(target_);
    if (placement_ == Placement::kOwnDirectory && !old && !policy_.force &&
        !HoldsOnlyTemporaries(target_)) {
      // The directory was filled by someone else while this set was being written.
      Refuse(Quoted(dir_) + " is no longer empty and holds no " + kManifestName +
             "; nothing was written. Give a new directory, or --force");
    }
    for (const std::string& f : files) CheckTarget(f, old);
    if (!(staging_is_sibling_ && old && CommitBySwap(*old, files))) CommitFileByFile(old, files);
  }
  committed_ = true;
  ::close(staging_lock_);  // after a rename it locks the output directory itself
  staging_lock_ = -1;
  std::vector<fs::path> finals;
  for (const std::string& f : files) finals.push_back(dir_ / f);
  return finals;
}

// A new directory: the staging directory, manifest and all, renamed into place. False when
// the target appeared meanwhile (then the caller merges file by file).
bool OutputSet::CommitNewDirectory(const std::vector<std::string>& files) {
  WriteWholeFile(staging_ / kManifestName, ManifestText(Updated(std::nullopt, files)));
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) {
    return true;
  }
  if (errno == EINVAL && !fs::exists(target_) && ::rename(staging_.c_str(), target_.c_str()) == 0) {
    return true;  // a file system without RENAME_NOREPLACE
  }
  if (errno != EEXIST && errno != ENOTEMPTY && errno != EINVAL) Fail("create", dir_, errno);
  fs::remove(staging_ / kManifestName);
  return false;
}

// A directory holding only vtolsim's files (each listed, unchanged, and no directory that
// holds none of them): the new set, hard links to the other outputs' files and the new
// manifest are assembled beside it and swapped in with one rename; then the old tree's
// listed files are removed. False when the directory holds anything else or the file system
// cannot do it; nothing has changed then.
bool OutputSet::CommitBySwap(const Manifest& old, const std::vector<std::string>& files) {
  const Listing present = ListBelow(target_);
  if (!present.others.empty()) return false;
  for (const std::string& f : present.files) {
    if (f != kManifestName && !old.OwnsUnmodified(target_, f)) return false;
  }
  for (const std::string& d : present.dirs) {
    const std::string prefix = d + "/";
    if (std::none_of(present.files.begin(), present.files.end(),
                     [&](const std::string& f) { return f.starts_with(prefix); })) {
      return false;  // an empty directory: not vtolsim's to move
    }
  }
  std::vector<fs::path> links;
  const auto undo = [&] {
    for (const fs::path& l : links) fs::remove(l);
    fs::remove(staging_ / kManifestName);
    return false;
  };
  for (const std::string& f : present.files) {
    const std::string* owner = old.OwnerOf(f);
    if (f == kManifestName || Contains(files, f) || (owner && *owner == name_)) {
      continue;  // replaced, or a stale file of this output
    }
    const fs::path link = staging_ / f;
    MakeParents(link, dir_);
    if (::link((target_ / f).c_str(), link.c_str()) != 0) return undo();
    links.push_back(link);
  }
  WriteWholeFile(staging_ / kManifestName, ManifestText(Updated(old, files)));
  struct stat s {};
  if (::stat(target_.c_str(), &s) == 0) ::chmod(staging_.c_str(), s.st_mode & 07777);
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    return undo();
  }
  // staging_ now holds the old tree: remove the files the old manifest lists (and were
  // checked above), then the directories they leave empty.
  for (const std::string& f : present.files) {
    if (::unlink((staging_ / f).c_str()) == 0) {
      PruneEmptyParents((staging_ / f).parent_path(), staging_);
    }
  }
  if (::rmdir(staging_.c_str()) != 0) {
    // Something was put into the old directory during the swap. It is not ours: it gets a
    // visible name beside the output (a temporary's name would be removed as stale).
    const std::string stem = target_.filename().string() + ".vtolsim-kept-";
    for (int n = 1; n < 1000; ++n) {
      const fs::path kept = target_.parent_path() / (stem + std::to_string(n));
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, kept.c_str(), RENAME_NOREPLACE) == 0) {
        std::cerr << "vtolsim: warning: files were put into " << Quoted(dir_)
                  << " while vtolsim replaced it; they are in " << Quoted(kept) << "\n";
        return true;
      }
    }
    std::cerr << "vtolsim: warning: files were put into " << Quoted(dir_)
              << " while vtolsim replaced it; they are in " << Quoted(staging_)
              << ": move them out before vtolsim writes there again\n";
  }
  return true;
}

// Each file renamed into place (atomic per file; if one fails, those already renamed are
// put back from hard links kept of the old files), then the manifest, then this output's
// stale files removed.
void OutputSet::CommitFileByFile(const std::optional<Manifest>& old,
                                 const std::vector<std::string>& files) {
  const Manifest updated = Updated(old, files);  // read from staging, before any rename
  const fs::path backup = staging_ / TemporaryName("old");
  struct Moved {
    fs::path final_path, old_link;  // old_link: a hard link to the file it replaced, or empty
    bool replaced = false;
  };
  std::vector<Moved> done;
  const auto roll_back = [&] {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      if (!it->replaced) {
        ::unlink(it->final_path.c_str());  // it was new: remove ours, and directories made for it
        PruneEmptyParents(it->final_path.parent_path(), target_);
      } else if (!it->old_link.empty()) {
        ::rename(it->old_link.c_str(), it->final_path.c_str());
      }  // else the old file could not be linked and is lost to the new one
    }
  };
  for (const std::string& f : files) {
    Moved m{target_ / f, {}, fs::exists(fs::symlink_status(target_ / f))};
    try {
      if (m.replaced) {
        m.old_link = backup / f;
        MakeParents(m.old_link, dir_);
        if (::link(m.final_path.c_str(), m.old_link.c_str()) != 0) m.old_link.clear();
      }
      MakeParents(m.final_path, dir_);
    } catch (...) {
      roll_back();
      throw;
    }
    if (::rename((staging_ / f).c_str(), m.final_path.c_str()) != 0) {
      const int error = errno;
      roll_back();
      Fail("write", m.final_path, error);
    }
    done.push_back(m);
  }
  const fs::path manifest = staging_ / kManifestName;
  try {
    WriteWholeFile(manifest, ManifestText(updated));
  } catch (...) {
    roll_back();
    throw;
  }
  if (::rename(manifest.c_str(), (target_ / kManifestName).c_str()) != 0) {
    const int error = errno;
    roll_back();
    Fail("write", target_ / kManifestName, error);
  }
  if (old && old->outputs.count(name_)) {
    for (const auto& [f, record] : old->outputs.at(name_).files) {
      if (Contains(files, f)) continue;
      if (UnlinkBelow(target_, f, record)) PruneEmptyParents((target_ / f).parent_path(), target_);
    }
  }
  std::error_code ignored;
  fs::remove_all(staging_, ignored);  // empty directories and the backup links
}

FileOutput::FileOutput(const fs::path& file, OutputPolicy policy)
    : set_(
          [&] {
            if (!file.has_filename() || file.filename() == "." || file.filename() == "..") {
              Refuse(Quoted(file) + " is not a file name");
            }
            std::error_code error;
            if (fs::is_directory(fs::symlink_status(file, error))) {
              Refuse(Quoted(file) + " is a directory; give a file name, e.g. " +
                     Quoted(file / "out.json"));
            }
            return file.parent_path();
          }(),
          file.filename().string(), Placement::kIntoDirectory, policy),
      temp_(set_.Stage(file.filename().string())) {}

fs::path FileOutput::Commit() {
  return set_.Commit().front();
}

}  // namespace vtol::base
