// Image: an 8-bit sRGB RGBA picture, rows top to bottom, as written to PNG and ffmpeg.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace vtol::render {

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgba;  // width_px * height_px * 4 bytes, row 0 at the top

  const uint8_t* Pixel(int x, int y) const {
    return &rgba[(static_cast<size_t>(y) * static_cast<size_t>(width_px) + static_cast<size_t>(x)) *
                 4];
  }
};

// Writes a PNG (RGB, alpha dropped), every byte checked. Throws base::OutputFailed when the
// file cannot be written whole (a full disk).
void WritePng(const Image& image, const std::filesystem::path& path);

}  // namespace vtol::render
