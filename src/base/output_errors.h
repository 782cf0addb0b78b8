// The two ways writing an output can fail, told apart because they have different exit
// codes (docs/OUTPUTS.md): a refused path is the user's to fix (exit 2), a failed write is
// the machine's (exit 1: a full disk, an I/O error, a helper program that died).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace vtol::base {

// The output path cannot be used as given: a directory vtolsim did not write, a file in
// the way, a protected directory, no permission, a read-only file system. Nothing was
// written.
class OutputRefused : public std::runtime_error {
 public:
  explicit OutputRefused(const std::string& message) : std::runtime_error(message) {}
};

// Writing failed part-way (ENOSPC, EIO, a short write). The previous outputs are intact and
// no temporary is left.
class OutputFailed : public std::runtime_error {
 public:
  explicit OutputFailed(const std::string& message) : std::runtime_error(message) {}
};

// 'path', for messages. Appended rather than "'" + ...: GCC 12 warns falsely (-Wrestrict)
// on a literal plus a temporary string.
inline std::string Quoted(const std::filesystem::path& path) {
  std::string quoted(1, '\'');
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

}  // namespace vtol::base
