#include "render/ycbcr.h"

#include <string>

#include "render/error.h"

namespace vtol::render {
namespace {

// BT.709: Y' = 0.2126 R' + 0.7152 G' + 0.0722 B'; Cb = (B' - Y') / 1.8556, Cr = (R' - Y') /
// 1.5748; scaled to limited range, 219 levels of luma and 224 of chroma per 255 of input.
constexpr double kKr = 0.2126, kKg = 0.7152, kKb = 0.0722;
constexpr double kLuma = 219.0 / 255.0, kChroma = 224.0 / 255.0;
constexpr int kShift = 16;  // fixed-point fraction bits

constexpr int Fixed(double c) {
  return static_cast<int>(c * (1 << kShift) + (c < 0 ? -0.5 : 0.5));
}
constexpr int kYr = Fixed(kKr * kLuma), kYg = Fixed(kKg * kLuma), kYb = Fixed(kKb * kLuma);
constexpr int kCbR = Fixed(-kKr / (2 * (1 - kKb)) * kChroma);
constexpr int kCbG = Fixed(-kKg / (2 * (1 - kKb)) * kChroma);
constexpr int kCbB = Fixed(0.5 * kChroma);
constexpr int kCrR = Fixed(0.5 * kChroma);
constexpr int kCrG = Fixed(-kKg / (2 * (1 - kKr)) * kChroma);
constexpr int kCrB = Fixed(-kKb / (2 * (1 - kKr)) * kChroma);

}  // namespace

__attribute__((target_clones("avx2", "default"))) void ToYcbcr420Bt709(
    const Image& frame, std::vector<uint8_t>* planes) {
  const int w = frame.width_px, h = frame.height_px;
  if (w % 2 != 0 || h % 2 != 0) {
    throw Error("YCbCr 4:2:0 needs an even width and height, got " + std::to_string(w) + "x" +
                std::to_string(h));
  }
  const size_t luma_size = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t chroma_w = static_cast<size_t>(w / 2),
               chroma_size = chroma_w * static_cast<size_t>(h / 2);
  planes->resize(luma_size + 2 * chroma_size);
  uint8_t* y_plane = planes->data();
  uint8_t* cb_plane = y_plane + luma_size;
  uint8_t* cr_plane = cb_plane + chroma_size;
  const uint8_t* rgba = frame.rgba.data();
  constexpr int kYOffset = (16 << kShift) + (1 << (kShift - 1));  // + 0.5: rounds
  for (size_t i = 0; i < luma_size; ++i) {
    const uint8_t* p = rgba + 4 * i;
    y_plane[i] = static_cast<uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + kYOffset) >> kShift);
  }
  // Chroma from the sums of 2x2 blocks: two more fraction bits for the division by 4.
  constexpr int kCShift = kShift + 2;
  constexpr int kCOffset = (128 << kCShift) + (1 << (kCShift - 1));
  for (int cy = 0; cy < h / 2; ++cy) {
    const uint8_t* top = rgba + 4 * static_cast<size_t>(2 * cy) * static_cast<size_t>(w);
    const uint8_t* bottom = top + 4 * static_cast<size_t>(w);
    for (size_t cx = 0; cx < chroma_w; ++cx) {
      const size_t a = 8 * cx, b = a + 4;
      const int r = top[a] + top[b] + bottom[a] + bottom[b];
      const int g = top[a + 1] + top[b + 1] + bottom[a + 1] + bottom[b + 1];
      const int bl = top[a + 2] + top[b + 2] + bottom[a + 2] + bottom[b + 2];
      const size_t o = static_cast<size_t>(cy) * chroma_w + cx;
      cb_plane[o] = static_cast<uint8_t>((kCbR * r + kCbG * g + kCbB * bl + kCOffset) >> kCShift);
      cr_plane[o] = static_cast<uint8_t>((kCrR * r + kCrG * g + kCrB * bl + kCOffset) >> kCShift);
    }
  }
}

}  // namespace vtol::render
