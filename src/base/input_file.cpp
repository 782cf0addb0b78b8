#include "base/input_file.h"

#include <string>

#include "base/input_error.h"

namespace vtol::base {

namespace fs = std::filesystem;

namespace {

const char* KindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::character:
    case fs::file_type::block:
      return "a device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

void CheckInputFile(const fs::path& path, std::string_view what, std::uintmax_t max_bytes) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || status.type() == fs::file_type::not_found) {
    throw InputError(path, 0,
                     "cannot open the " + std::string(what) + " (" +
                         (error ? error.message() : "No such file or directory") + ")");
  }
  if (status.type() != fs::file_type::regular) {
    throw InputError(
        path, 0,
        "the " + std::string(what) + " is " + KindOf(status.type()) + ", not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error && size > max_bytes) {
    throw InputError(path, 0,
                     "the " + std::string(what) + " is " + std::to_string(size) +
                         " bytes; vtolsim reads one of at most " + std::to_string(max_bytes) +
                         " bytes");
  }
}

}  // namespace vtol::base
