#include "base/checked_file.h"

#include <fcntl.h>
#include <sys/stat.h>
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

// The file opened once and checked (base/input_file.h), then read in chunks up to max_bytes
// whatever its size said: a file may grow, and /proc's say they are empty.
std::string ReadWholeFile(const std::filesystem::path& path, std::string_view what,
                          std::uintmax_t max_bytes) {
  const InputFile file = OpenInputFile(path, what, max_bytes);
  std::string bytes;
  struct stat opened {};
  if (::fstat(::fileno(file.get()), &opened) == 0) {
    bytes.reserve(static_cast<std::size_t>(opened.st_size));  // at most max_bytes: checked
  }
  char chunk[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) {
    if (bytes.size() + n > max_bytes) RefuseTooLarge(path, what, max_bytes);
    bytes.append(chunk, n);
  }
  if (std::ferror(file.get()) != 0) {
    throw InputError(path, 0,
                     "cannot read the " + std::string(what) + " (" + SystemMessage(errno) + ")");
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
