// The RGBA -> YCbCr 4:2:0 conversion against the BT.709 definitions, limited range:
// Y = 16 + 219 (0.2126 R' + 0.7152 G' + 0.0722 B'), Cb = 128 + 224 (B' - Y') / 1.8556,
// Cr = 128 + 224 (R' - Y') / 1.5748, with R', G', B' in 0..1.
#include <gtest/gtest.h>

#include <array>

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

}  // namespace
}  // namespace vtol::render
