// Writing a file where every byte is accounted for: each write(2), the fsync and the close
// are checked, so a full disk is an error and never a short file that looks complete.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "base/input_file.h"

namespace vtol::base {

// A file written piece by piece, for text too large to build whole in memory first (a
// log of millions of rows). Every call throws OutputFailed naming the path and the
// system's reason; the destructor closes a file that Close() did not reach.
class CheckedFile {
 public:
  explicit CheckedFile(const std::filesystem::path& path);  // creates or truncates it
  ~CheckedFile();
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  void Write(std::string_view bytes);
  void Close();  // fsync, then close

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// Creates (or truncates) `path` and writes `bytes`; fsyncs and closes it. Throws
// OutputFailed naming the path and the system's reason.
void WriteWholeFile(const std::filesystem::path& path, std::string_view bytes);

// The whole of `path` in one string. Throws InputError "PATH: cannot open the WHAT (reason)"
// or "cannot read the WHAT (...)"; `what` names the kind of file ("scene file"). Only a
// regular file of at most max_bytes is read (base/input_file.h).
std::string ReadWholeFile(const std::filesystem::path& path, std::string_view what,
                          std::uintmax_t max_bytes = kMaxTextFileBytes);

// Flushes a file that another program wrote (gnuplot, ffmpeg) to the disk before it is
// renamed into place; throws OutputFailed.
void SyncFile(const std::filesystem::path& path);

// The system's message for errno `error`, e.g. "No space left on device".
std::string SystemMessage(int error);

}  // namespace vtol::base
