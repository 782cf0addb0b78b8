#include "render/png_sequence.h"

#include <fmt/format.h>

namespace vtol::render {

std::string PngSequence::FileName(int64_t index) {
  return fmt::format("frame_{:06}.png", index);
}

void PngSequence::Write(const Image& frame, int64_t index) {
  WritePng(frame, dir_ / FileName(index));
}

}  // namespace vtol::render
