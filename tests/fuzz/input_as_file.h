// For the fuzz targets of readers that take a path (the log and table readers check that
// it names a regular file, then read it): the input written to one file of this process, in
// a folder of its own in memory (/dev/shm, else TMPDIR), made anew for every input. (A file
// truncated and rewritten on ext4 is flushed to the disk on close: a hundred times slower.)
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace vtol::fuzz {

// The folder, removed when the process ends (a crash leaves it, with the input that crashed).
class InputFolder {
 public:
  InputFolder() {
    const char* tmp = std::getenv("TMPDIR");
    const std::string parent = std::filesystem::is_directory("/dev/shm") ? "/dev/shm"
                               : tmp && *tmp                             ? tmp
                                                                         : "/tmp";
    std::string pattern = parent + "/vtolsim-fuzz-input.XXXXXX";
    if (!::mkdtemp(pattern.data())) std::abort();
    path_ = pattern;
  }
  ~InputFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  InputFolder(const InputFolder&) = delete;
  InputFolder& operator=(const InputFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// `name` is the file's name (its extension, for a reader that looks at it).
inline std::filesystem::path InputAsFile(const std::uint8_t* data, std::size_t size,
                                         const std::string& name) {
  static const InputFolder folder;
  const std::filesystem::path path = folder.path() / name;
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) std::abort();
  return path;
}

}  // namespace vtol::fuzz
