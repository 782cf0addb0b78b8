// libFuzzer target: the study spec reader (study::ParseStudySpec) on any bytes, then the
// cases it makes (the first few of them: a spec may make 2^64).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/input_error.h"
#include "study/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const vtol::study::StudySpec spec =
        vtol::study::ParseStudySpec(text, VTOL_FUZZ_DATA_DIR "/studies/fuzz.toml");
    const std::uint64_t cases = std::min<std::uint64_t>(vtol::study::CaseCount(spec), 4);
    for (std::uint64_t i = 0; i < cases; ++i) {
      vtol::study::CaseSettings(vtol::study::CaseValues(spec, i));
    }
  } catch (const vtol::InputError&) {
  }
  return 0;
}
