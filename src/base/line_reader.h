// LineReader: the lines of an open file, read in chunks. A line is held only until the
// next one is asked for, and one longer than the reader's limit is refused before it is
// held whole: a file that is not ours (one endless line) costs no more memory than that.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace vtol::base {

class LineReader {
 public:
  // `what` names the kind of file in messages ("run log", "table"). Throws InputError
  // naming the path: "cannot read the WHAT (reason)", or, for a line longer than
  // max_line_bytes, "PATH:N: a line longer than M bytes: not a WHAT vtolsim wrote".
  LineReader(std::FILE* file, const std::filesystem::path& path, std::string what,
             std::size_t max_line_bytes);

  // The next line, without its '\n' (the last may lack one); false at the end of the file.
  bool Next(std::string_view* line);

  int number() const { return number_; }  // the line Next returned last, 1-based

 private:
  void Fill();
  [[noreturn]] void TooLong() const;

  std::FILE* file_;
  std::filesystem::path path_;
  std::string what_;
  std::size_t max_line_bytes_;
  std::string buffer_;
  std::size_t start_ = 0;  // where the next line begins in buffer_
  int number_ = 0;
  bool at_end_ = false;
};

}  // namespace vtol::base
