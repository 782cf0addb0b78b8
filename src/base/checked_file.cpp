#include "base/checked_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "base/input_error.h"
#include "base/input_file.h"
#include "base/output_errors.h"
#include "base/temporaries.h"

namespace vtol::base {
namespace {

// Named as the file will be once in place; the temporary vtolsim was writing is gone by the
// time the user reads this.
[[noreturn]] void Fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw OutputFailed("cannot " + what + " " + Quoted(FinalPathOf(path)) + ": " +
                     SystemMessage(error));
}

}  // namespace

std::string SystemMessage(int error) {
  return std::strerror(error);
}

CheckedFile::CheckedFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) Fail("create", path, errno);
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void CheckedFile::Write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail("write", path_, n < 0 ? errno : ENOSPC);  // zero bytes: no room
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void CheckedFile::Close() {
  if (::fsync(fd_) != 0) Fail("write", path_, errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) Fail("write", path_, errno);
}

void WriteWholeFile(const std::filesystem::path& path, std::string_view bytes) {
  CheckedFile file(path);
  file.Write(bytes);
  file.Close();
}

// One read into a string reserved to the file's size: a 4 MB log is never copied.
std::string ReadWholeFile(const std::filesystem::path& path, std::string_view what,
                          std::uintmax_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw InputError(path, 0,
                     "cannot open the " + std::string(what) + " (" + SystemMessage(errno) + ")");
  }
  std::string bytes;
  std::error_code ignored;  // a size unknown (a pipe) just means no reservation
  const auto size = std::filesystem::file_size(path, ignored);
  if (!ignored) bytes.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.append(chunk, n);
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) {
    throw InputError(path, 0,
                     "cannot read the " + std::string(what) + " (" + SystemMessage(error) + ")");
  }
  return bytes;
}

void SyncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) Fail("open", path, errno);
  const int result = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0) Fail("write", path, error);
}

}  // namespace vtol::base
