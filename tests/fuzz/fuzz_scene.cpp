// libFuzzer target: the scene reader (io::ParseScene) on any bytes, and the same text with
// its first line taken as a --set setting (KEY=VALUE) over the rest. A refusal is
// InputError; anything else - a crash, a sanitizer report, another exception, a hang - is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "base/input_error.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vtol::io::ParseScene(text, "fuzz.toml");
  } catch (const vtol::InputError&) {
  }
  const std::size_t newline = text.find('\n');
  if (newline == std::string_view::npos) return 0;
  try {
    vtol::io::ParseSceneWith(text.substr(newline + 1), "fuzz.toml",
                             {{std::string(text.substr(0, newline)), "--set"}});
  } catch (const vtol::InputError&) {
  }
  return 0;
}
