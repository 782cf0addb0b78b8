// libFuzzer target: the vehicle reader (io::ParseVehicle) on any bytes, read as if it lay in
// the shipped vehicles/ (so that its table folder, "../tables", is the shipped tables).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/input_error.h"
#include "io/vehicle_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vtol::io::ParseVehicle(text, VTOL_FUZZ_DATA_DIR "/vehicles/fuzz.toml");
  } catch (const vtol::InputError&) {
  }
  return 0;
}
