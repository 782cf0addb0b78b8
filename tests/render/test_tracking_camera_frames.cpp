// Frames of the tracking cameras (tower, approach) rendered headless: the helicopter's
// pixels lie where the camera's projection of its bounding box says, along the approach.
// Its pixels are found as the difference between the frame and the same camera's frame
// with the aircraft far out of sight (20 km up), so no colour class is assumed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "model_geometry.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
#include "shared_renderer.h"
#include "synthetic_log.h"
#include "test_util.h"

namespace vtol::render {
namespace {

constexpr int kW = testing::kFrameW, kH = testing::kFrameH;
const std::filesystem::path kAssets = VTOL_ASSET_DIR_FOR_TESTS;

bool Differs(const Image& a, const Image& b, int x, int y) {
  const uint8_t *p = a.Pixel(x, y), *q = b.Pixel(x, y);
  int most = 0;
  for (int k = 0; k < 3; ++k) most = std::max(most, std::abs(int{p[k]} - int{q[k]}));
  return most > 12;
}

class TrackingCameraFrames : public testing::SharedRendererTest {};

TEST_F(TrackingCameraFrames, TheHelicopterIsWhereTheProjectionPutsIt) {
  const testing::HelicopterShape shape = testing::LoadHelicopterShape(kAssets);
  const FlightLog log = MakeSyntheticApproach(0.0, 0.5);
  for (const CameraKind kind : {CameraKind::kTower, CameraKind::kApproach}) {
    // Far out, on the glide slope, short final, abeam the approach camera, the hover.
    for (const double x_m : {-3000.0, -1500.0, -400.0, -95.0, -10.0}) {
      const auto row =
          std::find_if(log.x_m.begin(), log.x_m.end(), [&](double x) { return x >= x_m; });
      ASSERT_NE(row, log.x_m.end());
      FlightSample s = SampleAt(log, log.t_s[size_t(row - log.x_m.begin())]);
      s.h_m = std::max(s.h_m, 2.0);  // the fixture flares to h = 0; a landed aircraft logs 2 m
      const AircraftPose pose = PoseFromSample(s);
      const Camera camera = MakeCamera(kind, pose, float(kW) / float(kH));
      FlightSample gone = s;
      gone.x_m = 0.0;
      gone.h_m = 20000.0;
      Image with, without;
      renderer().Render(s, camera, CameraName(kind), nullptr, &with);
      renderer().Render(gone, camera, CameraName(kind), nullptr, &without);
      const std::string at = CameraName(kind) + " at x = " + std::to_string(s.x_m);

      // The projected bounding box, and a margin for the edge smoothing.
      float x0 = kW, x1 = 0.0f, y0 = kH, y1 = 0.0f;
      for (int c = 0; c < 8; ++c) {
        const Vec3f corner = shape.box.Corner(c);
        const Vec2f p = *camera.ProjectToPixel(
            (pose.ModelToWorld() * Vec4f(corner.x(), corner.y(), corner.z(), 1.0f)).head<3>(), kW,
            kH);
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
      }
      const int left = std::max(0, int(x0) - 3), right = std::min(kW - 1, int(x1) + 3);
      const int top = std::max(0, int(y0) - 3), bottom = std::min(kH - 1, int(y1) + 3);
      const Vec2f cg = *camera.ProjectToPixel(pose.cg_m, kW, kH);
      EXPECT_TRUE(Differs(with, without, int(cg.x()), int(cg.y())))
          << at << ": no aircraft at the c.g.";
      // Nothing of the aircraft outside the box. Below the c.g.'s row its shadow on the
      // ground may show beside it: only the rows above it are checked there.
      int outside = 0, inside = 0;
      for (int y = 0; y < int(cg.y()); ++y) {
        for (int x = 0; x < kW; ++x) {
          const bool in_box = x >= left && x <= right && y >= top && y <= bottom;
          if (!in_box && Differs(with, without, x, y)) ++outside;
        }
      }
      for (int y = top; y <= bottom; ++y) {
        for (int x = left; x <= right; ++x) inside += Differs(with, without, x, y) ? 1 : 0;
      }
      EXPECT_EQ(outside, 0) << at;
      // And the box is not mostly empty: the aircraft fills a good part of it.
      EXPECT_GT(inside, (right - left + 1) * (bottom - top + 1) / 8) << at;
    }
  }
}

}  // namespace
}  // namespace vtol::render
