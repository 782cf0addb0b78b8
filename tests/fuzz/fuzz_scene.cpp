// libFuzzer target: the scene reader (io::ParseScene) on any bytes. A refusal is InputError;
// anything else - a crash, a sanitizer report, another exception, a hang - is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/input_error.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vtol::io::ParseScene(text, "fuzz.toml");
  } catch (const vtol::InputError&) {
  }
  return 0;
}
