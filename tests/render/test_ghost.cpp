// The compare video's ghost (render/ghost.h): a second log's aircraft drawn translucent in
// the first's frame, at the pixels the camera projection gives for its logged position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/camera.h"
#include "render/error.h"
#include "render/frame_renderer.h"
#include "render/ghost.h"
#include "shared_renderer.h"
#include "synthetic_log.h"
#include "test_util.h"

namespace vtol::render {
namespace {

using testing::PixelAt;
using testing::Rgb;

constexpr int kW = testing::kFrameW, kH = testing::kFrameH;

// The second run: the synthetic approach displaced along the whole flight, so that the two
// aircraft stand apart in the frame (a point-mass model's error, exaggerated).
FlightLog Displaced(FlightLog log, double dx_m, double dh_m) {
  for (double& x : log.x_m) x += dx_m;
  for (double& h : log.h_m) h += dh_m;
  return log;
}

Vec3f WorldOf(const FlightSample& s) {
  return Vec3f(static_cast<float>(s.x_m), static_cast<float>(s.h_m), 0.0f);
}

// Sum over a 3 x 3 block around p of |a - b| over the three channels.
int BlockDifference(const Image& a, const Image& b, const Vec2f& p) {
  int sum = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = std::clamp(static_cast<int>(p.x()) + dx, 0, kW - 1);
      const int y = std::clamp(static_cast<int>(p.y()) + dy, 0, kH - 1);
      const Rgb ca = PixelAt(a, x, y), cb = PixelAt(b, x, y);
      sum += std::abs(ca.r - cb.r) + std::abs(ca.g - cb.g) + std::abs(ca.b - cb.b);
    }
  }
  return sum;
}

class GhostFrame : public testing::SharedRendererTest {
 protected:
  static Image Render(const FlightSample& s, const Camera& camera, const Ghost* ghost) {
    Image image;
    renderer().Render(s, camera, "test", nullptr, &image, ghost);
    return image;
  }
  static Vec2f Pixel(const Camera& camera, const Vec3f& world) {
    const std::optional<Vec2f> p = camera.ProjectToPixel(world, kW, kH);
    EXPECT_TRUE(p);
    if (!p) return Vec2f(0, 0);
    EXPECT_TRUE(p->x() >= 1 && p->x() < kW - 1 && p->y() >= 1 && p->y() < kH - 1)
        << "(" << p->x() << ", " << p->y() << ")";
    return *p;
  }
};

// Both aircraft at the pixels their logs place them, for the cameras that follow the first
// (the tower's, 2 km away mid-approach, sees the two 12 px apart): the ghost's pixels differ from
// the frame of the first log alone, the first aircraft's are those of that frame and differ from
// the ground and sky behind it.
TEST_F(GhostFrame, BothAircraftAreWhereTheirLogsPlaceThem) {
  const FlightLog solid_log = MakeSyntheticApproach();
  const FlightLog ghost_log = Displaced(solid_log, 28.0, 7.0);
  const double t_s = solid_log.t_s[solid_log.size() / 2];
  const FlightSample solid = SampleAt(solid_log, t_s);
  const Ghost ghost{SampleAt(ghost_log, t_s), "rigid", "point-mass"};
  FlightSample nobody = solid;  // the scene behind the first aircraft, without it
  nobody.x_m -= 5000.0;
  for (const CameraKind kind : {CameraKind::kChase, CameraKind::kSide}) {
    SCOPED_TRACE(CameraName(kind));
    const Camera camera = MakeCamera(kind, PoseFromSample(solid), float(kW) / float(kH));
    const Image both = Render(solid, camera, &ghost);
    const Image alone = Render(solid, camera, nullptr);
    const Image background = Render(nobody, camera, nullptr);
    const Vec2f solid_px = Pixel(camera, WorldOf(solid));
    const Vec2f ghost_px = Pixel(camera, WorldOf(ghost.sample));
    ASSERT_GT((solid_px - ghost_px).norm(), 20.0f) << "the test needs them apart";
    EXPECT_GT(BlockDifference(both, alone, ghost_px), 9 * 15) << "no ghost at its pixel";
    EXPECT_EQ(BlockDifference(both, alone, solid_px), 0) << "the ghost drawn over the first";
    EXPECT_GT(BlockDifference(alone, background, solid_px), 9 * 30) << "no first aircraft";
  }
}

// The ghost is the aircraft drawn at kGhostAlpha over the scene: at its pixel the frame
// lies that fraction of the way from the scene without it to the aircraft drawn opaque
// there. The side camera sees its c.g. clear of the rotor discs (which the ghost leaves out).
TEST_F(GhostFrame, TheGhostIsTheAircraftBlendedAtItsAlpha) {
  const FlightLog solid_log = MakeSyntheticApproach();
  const FlightLog ghost_log = Displaced(solid_log, 28.0, 7.0);
  const double t_s = solid_log.t_s[solid_log.size() / 2];
  const FlightSample solid = SampleAt(solid_log, t_s);
  const Ghost ghost{SampleAt(ghost_log, t_s), "rigid", "point-mass"};
  const Camera camera = MakeCamera(CameraKind::kSide, PoseFromSample(solid), float(kW) / float(kH));
  const Image both = Render(solid, camera, &ghost);
  const Image alone = Render(solid, camera, nullptr);
  const Image opaque = Render(ghost.sample, camera, nullptr);  // the second log drawn solid
  const Vec2f p = Pixel(camera, WorldOf(ghost.sample));
  const double full = BlockDifference(opaque, alone, p);
  ASSERT_GT(full, 9 * 40) << "the aircraft must stand out from the scene here";
  EXPECT_NEAR(BlockDifference(both, alone, p) / full, kGhostAlpha, 0.08);
}

TEST_F(GhostFrame, AFrameWithAGhostIsRepeatable) {
  const FlightLog solid_log = MakeSyntheticApproach();
  const FlightLog ghost_log = Displaced(solid_log, 28.0, 7.0);
  const double t_s = solid_log.t_s[solid_log.size() / 3];
  const FlightSample solid = SampleAt(solid_log, t_s);
  const Ghost ghost{SampleAt(ghost_log, t_s), "rigid", "point-mass"};
  const Camera camera =
      MakeCamera(CameraKind::kChase, PoseFromSample(solid), float(kW) / float(kH));
  const Image a = Render(solid, camera, &ghost);
  Render(solid, camera, nullptr);  // a frame without a ghost between: no state carried over
  const Image b = Render(solid, camera, &ghost);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba);
}

TEST(Ghost, TheLegendNamesBothRunsAndTheGhostsOffset) {
  FlightSample solid, other;
  solid.x_m = -700.0;
  solid.h_m = 70.0;
  other.x_m = -712.5;
  other.h_m = 71.25;
  const std::vector<std::string> lines = GhostLegendLines(solid, {other, "rigid", "point-mass"});
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "solid: rigid");
  EXPECT_EQ(lines[1], "ghost: point-mass");
  EXPECT_NE(lines[2].find("x -12.5 m"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("h +1.2 m"), std::string::npos) << lines[2];
}

TEST(Ghost, ARunIsNamedByItsDirectory) {
  EXPECT_EQ(RunLabel("runs/compare-run11/rigid"), "rigid");
  EXPECT_EQ(RunLabel("runs/compare-run11/point-mass/"), "point-mass");
  EXPECT_EQ(RunLabel("runs/compare-run11/point-mass/log.csv"), "point-mass");
  EXPECT_EQ(RunLabel("/tmp/a.csv"), "tmp");
}

TEST(Ghost, LogsOfDifferentStartTimesDoNotShareAClock) {
  const FlightLog a = MakeSyntheticApproach(-600.0, 0.1);
  FlightLog b = a;
  EXPECT_NO_THROW(CheckSharedClock(a, b));
  for (double& t : b.t_s) t += 2.0;
  b.source = "late.csv";
  try {
    CheckSharedClock(a, b);
    FAIL() << "accepted logs 2 s apart";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("late.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("clock"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtol::render
