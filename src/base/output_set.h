// One mechanism for every file vtolsim writes (docs/OUTPUTS.md: a user's files are sacred).
//
//   base::OutputSet out(dir, "run", base::Placement::kOwnDirectory, {.force = false});
//   WriteWholeFile(out.Stage("log.csv"), text);  // checked now, written to a temporary
//   ...                                          // more files, plots, a video
//   out.Commit();                                // all in place, or nothing changed
//
// An output set is the files one command writes into one directory. They are written into
// a hidden staging directory beside or inside the target and moved into place by Commit:
//   - a new directory appears whole by one rename;
//   - a directory that holds only vtolsim's files is swapped whole for the new one
//     (renameat2 RENAME_EXCHANGE), so a reader sees the old set or the new one;
//   - a directory that also holds other files gets each file renamed into place (each file
//     whole, old or new; put back from hard links if one fails), then the manifest, then
//     the output's stale files removed.
// Only files vtolsim wrote (base/manifest.h) are replaced or deleted; a file in the way
// that vtolsim did not write is refused (OutputRefused) unless `force`, which lets it be
// replaced by a file of the same name and never deletes anything. Destroyed uncommitted,
// the set removes its staging directory and any directory it created.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/manifest.h"

namespace vtol::base {

enum class Placement {
  // `--out DIR`: the directory is vtolsim's. It must be new, empty, or hold a manifest; it
  // may not be '/', the home directory, or the current directory or one above it.
  kOwnDirectory,
  // `--json FILE`, `plot RUN_DIR`: files put into an existing directory that may hold
  // anything else.
  kIntoDirectory,
};

struct OutputPolicy {
  bool force = false;  // replace a same-named file vtolsim did not write
};

class OutputSet {
 public:
  // Checks the directory (and, for an own directory, creates missing parents, removed again
  // if uncommitted). Throws OutputRefused.
  OutputSet(std::filesystem::path dir, std::string name, Placement placement,
            OutputPolicy policy = {});
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Checks now that DIR/relative may be written and returns where to write it instead.
  // Files written into staging() without Stage are part of the set too (checked at Commit).
  std::filesystem::path Stage(const std::string& relative);
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Checks again every file written into staging() so far against what is now at its
  // target (for a command with two outputs, before it commits the first). Throws
  // OutputRefused.
  void CheckStaged() const;

  // Moves every file under staging() into place and records them in the manifest; returns
  // their final paths. Throws OutputRefused (a conflict found now) or OutputFailed, with
  // nothing changed.
  std::vector<std::filesystem::path> Commit();

 private:
  void Prepare();                   // the constructor's checks and the staging directory
  void RemoveCreatedDirectories();  // those made by Prepare, if still empty
  void CheckTarget(const std::string& relative, const std::optional<Manifest>& manifest) const;
  std::vector<std::string> StagedFiles() const;
  // `old` with this output's record replaced by `files` (their sizes and mtimes read in
  // staging, which a rename keeps).
  Manifest Updated(const std::optional<Manifest>& old, const std::vector<std::string>& files) const;
  bool CommitNewDirectory(const std::vector<std::string>& files);
  bool CommitBySwap(const Manifest& old, const std::vector<std::string>& files);
  void CommitFileByFile(const std::optional<Manifest>& old, const std::vector<std::string>& files);

  std::filesystem::path dir_;     // as given, for messages
  std::filesystem::path target_;  // absolute, symlinks resolved
  std::string name_;              // the output's name in the manifest
  Placement placement_;
  OutputPolicy policy_;
  std::optional<Manifest> manifest_;  // as it was when the set was opened (for Stage)
  std::filesystem::path staging_;
  int staging_lock_ = -1;            // flock held on staging_ while this set lives (temporaries.h)
  bool staging_is_sibling_ = false;  // beside target_ (a swap is possible), else inside it
  bool target_existed_ = false;
  std::vector<std::filesystem::path> created_dirs_;
  bool committed_ = false;
};

// A single file (`--json FILE`, `--video FILE`): an output set of one file in the file's
// directory, named by the file.
class FileOutput {
 public:
  FileOutput(const std::filesystem::path& file, OutputPolicy policy = {});
  const std::filesystem::path& temp_path() const { return temp_; }  // write here
  void Check() const { set_.CheckStaged(); }
  std::filesystem::path Commit();

 private:
  OutputSet set_;
  std::filesystem::path temp_;
};

}  // namespace vtol::base
