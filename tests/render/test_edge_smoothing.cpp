// The FXAA pass (edge_smoothing.h) on small synthetic images: it blends only across edges,
// only between the colours on their two sides, and leaves flat areas and skipped rectangles
// as they are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>

#include "render/edge_smoothing.h"

namespace vtol::render {
namespace {

// A grey image `w` x `h` whose level at (x, y) is `level(x, y)`.
Image Grey(int w, int h, const std::function<uint8_t(int, int)>& level) {
  Image image{w, h, std::vector<uint8_t>(4u * static_cast<size_t>(w * h), 255)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &image.rgba[4u * static_cast<size_t>(y * w + x)];
      p[0] = p[1] = p[2] = level(x, y);
    }
  }
  return image;
}

Image Smoothed(Image image, const std::vector<SkipRect>& skip = {}) {
  std::vector<float> luma;
  std::vector<uint8_t> rows;
  SmoothEdges(&image, skip, &luma, &rows);
  return image;
}

constexpr uint8_t kDark = 60, kLight = 200;

// Dark below the line y = 10 + x / 4, light above: a shallow, aliased staircase.
uint8_t Staircase(int x, int y) {
  return 4 * y < 40 + x ? kLight : kDark;
}

TEST(EdgeSmoothing, FlatAndGentleImagesAreUnchanged) {
  const Image flat = Grey(64, 48, [](int, int) { return uint8_t{90}; });
  EXPECT_EQ(Smoothed(flat).rgba, flat.rgba);
  // One level a pixel: far below the contrast FXAA treats as an edge.
  const Image gradient =
      Grey(64, 48, [](int x, int y) { return static_cast<uint8_t>(60 + x + y); });
  EXPECT_EQ(Smoothed(gradient).rgba, gradient.rgba);
}

TEST(EdgeSmoothing, AStaircaseIsBlendedOnlyBesideItsEdgeAndBetweenItsColours) {
  const Image before = Grey(128, 64, Staircase);
  const Image after = Smoothed(before);
  int blended = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; ++x) {
      const uint8_t* p = &after.rgba[4u * static_cast<size_t>(y * 128 + x)];
      EXPECT_TRUE(p[0] == p[1] && p[1] == p[2]) << x << "," << y;  // grey stays grey
      EXPECT_EQ(p[3], 255);                                        // alpha untouched
      const bool beside_the_edge = Staircase(x, y - 1) != Staircase(x, y + 1) ||
                                   Staircase(x - 1, y) != Staircase(x + 1, y) ||
                                   Staircase(x, y) != Staircase(x, y - 1) ||
                                   Staircase(x, y) != Staircase(x, y + 1);
      EXPECT_TRUE(p[0] >= kDark && p[0] <= kLight) << x << "," << y;
      if (!beside_the_edge) {
        EXPECT_EQ(p[0], Staircase(x, y)) << x << "," << y;
      } else if (p[0] != kDark && p[0] != kLight) {
        ++blended;
      }
    }
  }
  // Along its 128 columns the edge has 32 steps; most pixels on it take an in-between level.
  EXPECT_GT(blended, 128);
}

TEST(EdgeSmoothing, SkippedRectanglesAndTinyImagesAreLeftAlone) {
  const Image before = Grey(128, 64, Staircase);
  const SkipRect skip{20, 0, 90, 64};
  const Image after = Smoothed(before, {skip});
  int changed_outside = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; ++x) {
      const size_t i = 4u * static_cast<size_t>(y * 128 + x);
      if (x >= skip.x0 && x < skip.x1) {
        EXPECT_EQ(after.rgba[i], before.rgba[i]) << x << "," << y;
      } else {
        changed_outside += after.rgba[i] != before.rgba[i];
      }
    }
  }
  EXPECT_GT(changed_outside, 0);
  // Narrower than FXAA's 3x3 neighbourhood: untouched; 3x3: only its centre may change.
  const auto checker = [](int x, int y) { return static_cast<uint8_t>((x + y) % 2 * 255); };
  for (const auto& [w, h] : {std::pair{2, 5}, std::pair{5, 2}}) {
    EXPECT_EQ(Smoothed(Grey(w, h, checker)).rgba, Grey(w, h, checker).rgba) << w << "x" << h;
  }
  Image three = Smoothed(Grey(3, 3, checker));
  std::copy_n(&Grey(3, 3, checker).rgba[16], 4, &three.rgba[16]);  // the centre put back
  EXPECT_EQ(three.rgba, Grey(3, 3, checker).rgba);
}

}  // namespace
}  // namespace vtol::render
