// The renderer's one exception type: a caller error (bad log, missing asset, missing
// ffmpeg, bad option) carrying a message fit for the user. Bugs are asserts, not Errors.
#pragma once

#include <stdexcept>
#include <string>

namespace vtol::render {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vtol::render
