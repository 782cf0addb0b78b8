// Outputs that appear whole or not at all: everything is written under a temporary name
// beside the final one and renamed into place on Commit; destroyed uncommitted, the
// temporary is removed (DESIGN.md: never a half-finished output).
#pragma once

#include <filesystem>

namespace vtol::render {

class AtomicOutput {
 public:
  // For a file (is_directory false) or a directory of files. Throws Error when the parent
  // directory does not exist, or the final path is an existing non-empty directory.
  AtomicOutput(std::filesystem::path final_path, bool is_directory);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  void Commit();  // throws Error if the rename fails

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool is_directory_;
  bool committed_ = false;
};

}  // namespace vtol::render
