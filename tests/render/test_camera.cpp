#include <gtest/gtest.h>

#include <iterator>

#include "render/camera.h"

namespace vtol::render {
namespace {

constexpr int kW = 320, kH = 180;

AircraftPose PoseAt(float x_m, float h_m, float theta_deg) {
  FlightSample s;
  s.x_m = x_m;
  s.h_m = h_m;
  s.theta_deg = theta_deg;
  return PoseFromSample(s);
}

TEST(Camera, NamesRoundTrip) {
  for (const auto kind : kAllCameraKinds) EXPECT_EQ(ParseCameraKind(CameraName(kind)), kind);
  EXPECT_EQ(ParseCameraKind("approach"), CameraKind::kApproach);
  EXPECT_EQ(CameraNames().size(), std::size(kAllCameraKinds));
  EXPECT_FALSE(ParseCameraKind("drone"));
}

TEST(Camera, PoseMapsTheLogToTheWorldFrame) {
  const AircraftPose pose = PoseAt(-500.0f, 40.0f, 90.0f);
  EXPECT_FLOAT_EQ(pose.cg_m.x(), -500.0f);
  EXPECT_FLOAT_EQ(pose.cg_m.y(), 40.0f);
  // Nose-up pitch turns the body's forward axis (+X) towards up (+Y).
  const Vec4f nose = pose.ModelToWorld() * Vec4f(1.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_NEAR(nose.y(), 1.0f, 1e-6f);
}

TEST(Camera, SideViewLooksAtTheAircraftWithDownrangeToTheRight) {
  const AircraftPose pose = PoseAt(-1000.0f, 100.0f, 0.0f);
  const Camera camera = MakeCamera(CameraKind::kSide, pose, float(kW) / float(kH));
  const Vec2f centre = *camera.ProjectToPixel(pose.cg_m, kW, kH);
  EXPECT_NEAR(centre.x(), kW / 2.0f, 0.01f);
  EXPECT_NEAR(centre.y(), kH / 2.0f, 0.01f);
  const Vec2f ahead = *camera.ProjectToPixel(pose.cg_m + Vec3f(5.0f, 0.0f, 0.0f), kW, kH);
  EXPECT_GT(ahead.x(), centre.x());
  const Vec2f above = *camera.ProjectToPixel(pose.cg_m + Vec3f(0.0f, 5.0f, 0.0f), kW, kH);
  EXPECT_LT(above.y(), centre.y());  // pixel rows grow downwards
}

TEST(Camera, TowerTracksAndCockpitLooksDownrange) {
  const AircraftPose pose = PoseAt(-300.0f, 30.0f, 3.0f);
  const Camera tower = MakeCamera(CameraKind::kTower, pose, float(kW) / float(kH));
  const Vec2f p = *tower.ProjectToPixel(pose.cg_m, kW, kH);
  EXPECT_NEAR(p.x(), kW / 2.0f, 0.01f);
  EXPECT_NEAR(p.y(), kH / 2.0f, 0.01f);
  const Camera cockpit = MakeCamera(CameraKind::kCockpit, pose, float(kW) / float(kH));
  EXPECT_TRUE(cockpit.inside_aircraft);
  // The touchdown point, 6 deg below the horizon, is in the middle of the view.
  const std::optional<Vec2f> touchdown = cockpit.ProjectToPixel(Vec3f::Zero(), kW, kH);
  ASSERT_TRUE(touchdown);
  EXPECT_NEAR(touchdown->x(), kW / 2.0f, kW / 6.0f);
  EXPECT_NEAR(touchdown->y(), kH / 2.0f, kH / 6.0f);
  EXPECT_FALSE(cockpit.ProjectToPixel(Vec3f(-2000.0f, 0.0f, 0.0f), kW, kH));  // behind
}

}  // namespace
}  // namespace vtol::render
