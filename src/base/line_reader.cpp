#include "base/line_reader.h"

#include <cerrno>
#include <utility>

#include "base/checked_file.h"
#include "base/input_error.h"

namespace vtol::base {

LineReader::LineReader(std::FILE* file, const std::filesystem::path& path, std::string what,
                       std::size_t max_line_bytes)
    : file_(file), path_(path), what_(std::move(what)), max_line_bytes_(max_line_bytes) {}

bool LineReader::Next(std::string_view* line) {
  for (;;) {
    const std::size_t newline = buffer_.find('\n', start_);
    const std::size_t end = newline != std::string::npos ? newline : buffer_.size();
    if (end - start_ > max_line_bytes_) TooLong();
    if (newline != std::string::npos || at_end_) {
      if (newline == std::string::npos && start_ == end) return false;
      *line = std::string_view(buffer_).substr(start_, end - start_);
      start_ = newline != std::string::npos ? newline + 1 : end;
      ++number_;
      return true;
    }
    Fill();  // a line not yet whole: at most one chunk more than the limit is held
  }
}

void LineReader::Fill() {
  buffer_.erase(0, start_);
  start_ = 0;
  char chunk[1 << 16];
  const std::size_t n = std::fread(chunk, 1, sizeof chunk, file_);
  buffer_.append(chunk, n);
  if (n < sizeof chunk) {
    if (std::ferror(file_) != 0) {
      throw InputError(path_, 0, "cannot read the " + what_ + " (" + SystemMessage(errno) + ")");
    }
    at_end_ = true;
  }
}

void LineReader::TooLong() const {
  throw InputError(path_, number_ + 1,
                   "a line longer than " + std::to_string(max_line_bytes_) + " bytes: not a " +
                       what_ + " vtolsim wrote");
}

}  // namespace vtol::base
