// The RGBA -> YCbCr 4:2:0 conversion against the BT.709 definitions, limited range:
// Y = 16 + 219 (0.2126 R' + 0.7152 G' + 0.0722 B'), Cb = 128 + 224 (B' - Y') / 1.8556,
// Cr = 128 + 224 (R' - Y') / 1.5748, with R', G', B' in 0..1.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "render/ycbcr.h"

namespace vtol::render {
namespace {

// A 2x2 frame of one colour: its Y, Cb and Cr.
std::array<int, 3> Convert(uint8_t r, uint8_t g, uint8_t b) {
  Image frame{2, 2, {r, g, b, 255, r, g, b, 255, r, g, b, 255, r, g, b, 255}};
  std::vector<uint8_t> planes;
  ToYcbcr420Bt709(frame, &planes);
  EXPECT_EQ(planes.size(), 6u);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(planes[i], planes[0]);
  return {planes[0], planes[4], planes[5]};
}

TEST(Ycbcr, PrimariesWhiteAndBlackGiveTheBt709Values) {
  EXPECT_EQ(Convert(255, 255, 255), (std::array<int, 3>{235, 128, 128}));
  EXPECT_EQ(Convert(0, 0, 0), (std::array<int, 3>{16, 128, 128}));
  EXPECT_EQ(Convert(255, 0, 0), (std::array<int, 3>{63, 102, 240}));  // 62.56, 102.34, 240
  EXPECT_EQ(Convert(0, 255, 0), (std::array<int, 3>{173, 42, 26}));   // 172.63, 41.66, 26.27
  EXPECT_EQ(Convert(0, 0, 255), (std::array<int, 3>{32, 240, 118}));  // 31.81, 240, 117.73
}

TEST(Ycbcr, ChromaIsTheMeanOfEachTwoByTwoBlock) {
  // 4x2: a left block half red, half black; a right block all white.
  const Image frame{
      4, 2, {255, 0, 0, 255, 0,   0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255,  //
             0,   0, 0, 255, 255, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255}};
  std::vector<uint8_t> planes;
  ToYcbcr420Bt709(frame, &planes);
  ASSERT_EQ(planes.size(), 8u + 2u + 2u);
  EXPECT_EQ(planes[0], 63);   // red
  EXPECT_EQ(planes[1], 16);   // black
  EXPECT_EQ(planes[2], 235);  // white
  // R' = 0.5 in the left block: Cb = 128 - 224 * 0.5 * 0.2126 / 1.8556, Cr = 128 + 56.
  EXPECT_EQ(planes[8], 115);  // 115.17
  EXPECT_EQ(planes[10], 184);
  EXPECT_EQ(planes[9], 128);  // white
  EXPECT_EQ(planes[11], 128);
}

// A whole 1280x720 frame (the vectorized loops, not only their ends) of 2x2 blocks, each of
// one random colour: every value is the definition's, rounded (the fixed-point
// coefficients add at most 3 * 255 / 2^17 = 0.006 to the rounding's 0.5).
TEST(Ycbcr, EveryValueOfAWholeFrameIsTheDefinitionsRounded) {
  constexpr int kW = 1280, kH = 720;
  Image frame{kW, kH, std::vector<uint8_t>(4u * kW * kH, 255)};
  uint32_t state = 12345;
  const auto random_byte = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<uint8_t>(state >> 24);
  };
  for (int by = 0; by < kH; by += 2) {
    for (int bx = 0; bx < kW; bx += 2) {
      const uint8_t rgb[3] = {random_byte(), random_byte(), random_byte()};
      for (int p = 0; p < 4; ++p) {
        uint8_t* px = &frame.rgba[4u * ((by + p / 2) * kW + bx + p % 2)];
        std::copy(rgb, rgb + 3, px);
      }
    }
  }
  std::vector<uint8_t> planes;
  ToYcbcr420Bt709(frame, &planes);
  ASSERT_EQ(planes.size(), kW * kH * 3u / 2u);
  const uint8_t* cb = planes.data() + kW * kH;
  const uint8_t* cr = cb + kW * kH / 4;
  double worst = 0.0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const uint8_t* px = &frame.rgba[4u * (y * kW + x)];
      const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0;
      const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      worst = std::max(worst, std::abs(planes[y * kW + x] - (16.0 + 219.0 * luma)));
      if (x % 2 == 0 && y % 2 == 0) {
        const int c = y / 2 * (kW / 2) + x / 2;
        worst = std::max(worst, std::abs(cb[c] - (128.0 + 224.0 * (b - luma) / 1.8556)));
        worst = std::max(worst, std::abs(cr[c] - (128.0 + 224.0 * (r - luma) / 1.5748)));
      }
    }
  }
  EXPECT_LE(worst, 0.5 + 0.006);
  EXPECT_GT(worst, 0.45);  // the values were rounded, not truncated or computed otherwise
}

}  // namespace
}  // namespace vtol::render
