#include "base/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <string>

#include "base/checked_file.h"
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

void RefuseTooLarge(const fs::path& path, std::string_view what, std::uintmax_t max_bytes,
                    std::optional<std::uintmax_t> size) {
  const std::string bytes = size ? std::to_string(*size) : "more than " + std::to_string(max_bytes);
  throw InputError(path, 0,
                   "the " + std::string(what) + " is " + bytes +
                       " bytes; vtolsim reads one of at most " + std::to_string(max_bytes) +
                       " bytes");
}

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
  if (error) {
    throw InputError(path, 0,
                     "cannot open the " + std::string(what) + " (" + error.message() + ")");
  }
  if (size > max_bytes) RefuseTooLarge(path, what, max_bytes, size);
}

InputFile OpenInputFile(const fs::path& path, std::string_view what, std::uintmax_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    throw InputError(path, 0,
                     "cannot open the " + std::string(what) + " (" + SystemMessage(errno) + ")");
  }
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    ::close(fd);
    throw InputError(path, 0, "the " + std::string(what) + " is not a regular file");
  }
  if (static_cast<std::uintmax_t>(opened.st_size) > max_bytes) {
    ::close(fd);
    RefuseTooLarge(path, what, max_bytes, static_cast<std::uintmax_t>(opened.st_size));
  }
  std::FILE* file = ::fdopen(fd, "rb");
  if (file == nullptr) {
    const int error = errno;
    ::close(fd);
    throw InputError(path, 0,
                     "cannot open the " + std::string(what) + " (" + SystemMessage(error) + ")");
  }
  return InputFile(file, &std::fclose);
}

}  // namespace vtol::base
