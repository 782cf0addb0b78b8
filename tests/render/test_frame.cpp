// Frames rendered headless (OSMesa, llvmpipe) and checked pixel by pixel where the camera
// projection puts the helicopter and the runway markings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/camera.h"
#include "render/error.h"
#include "render/frame_renderer.h"
#include "render/overlay.h"
#include "render/windsock.h"
#include "shared_renderer.h"
#include "test_util.h"

namespace vtol::render {
namespace {

using testing::Describe;
using testing::PixelAt;
using testing::Rgb;

constexpr int kW = testing::kFrameW, kH = testing::kFrameH;

FlightSample StateAt(double x_m, double h_m, double t_s = 10.0) {
  FlightSample s;
  s.t_s = t_s;
  s.x_m = x_m;
  s.h_m = h_m;
  s.phase = "test";
  return s;
}

class FrameTest : public testing::SharedRendererTest {
 protected:
  static Image Render(const FlightSample& s, const Camera& camera) {
    Image image;
    renderer().Render(s, camera, "test", nullptr, &image);
    return image;
  }
  static Image Render(const FlightSample& s, CameraKind kind) {
    Image image;
    renderer().Render(s, kind, nullptr, &image);
    return image;
  }
  // A camera looking straight down from height_m over (x_m, 0), +x up the picture and
  // +z (starboard) to the right.
  static Camera TopDown(float x_m, float height_m) {
    return MakeLookAtCamera(Vec3f(x_m, height_m, 0.0f), Vec3f(x_m, 0.0f, 0.0f), DegToRad(45.0f),
                            float(kW) / float(kH), Vec3f::UnitX());
  }
  static Rgb PixelOf(const Image& image, const Camera& camera, const Vec3f& world) {
    const std::optional<Vec2f> p = camera.ProjectToPixel(world, kW, kH);
    EXPECT_TRUE(p);
    const int x = static_cast<int>(p->x()), y = static_cast<int>(p->y());
    EXPECT_TRUE(x >= 0 && x < kW && y >= 0 && y < kH) << "(" << x << ", " << y << ")";
    return PixelAt(image, std::clamp(x, 0, kW - 1), std::clamp(y, 0, kH - 1));
  }
};

TEST_F(FrameTest, RunwayMarkingsAreWhereTheLayoutPutsThem) {
  const FlightSample far_away = StateAt(-3000.0, 250.0);  // the helicopter out of the picture
  const Camera over_touchdown = TopDown(0.0f, 150.0f);
  const Image td = Render(far_away, over_touchdown);
  const auto at = [&](float x, float z) { return PixelOf(td, over_touchdown, Vec3f(x, 0.03f, z)); };
  // The aiming-point blocks span x = -22.5..22.5 m: centred on the touchdown point x = 0.
  for (const float x : {-20.0f, 0.0f, 20.0f}) {
    EXPECT_TRUE(testing::IsWhitePaint(at(x, -7.5f))) << x << ": " << Describe(at(x, -7.5f));
    EXPECT_TRUE(testing::IsWhitePaint(at(x, 7.5f))) << x << ": " << Describe(at(x, 7.5f));
  }
  for (const float x : {-26.0f, 26.0f}) {
    EXPECT_TRUE(testing::IsAsphalt(at(x, -7.5f))) << x << ": " << Describe(at(x, -7.5f));
  }
  EXPECT_TRUE(testing::IsAsphalt(at(0.0f, -15.0f))) << Describe(at(0.0f, -15.0f));
  EXPECT_TRUE(testing::IsWhitePaint(at(0.0f, -21.0f))) << Describe(at(0.0f, -21.0f));  // edge
  EXPECT_TRUE(testing::IsGrass(at(0.0f, 60.0f))) << Describe(at(0.0f, 60.0f));

  const Camera over_threshold = TopDown(-65.0f, 120.0f);
  const Image th = Render(far_away, over_threshold);
  const auto at_th = [&](float x, float z) {
    return PixelOf(th, over_threshold, Vec3f(x, 0.03f, z));
  };
  EXPECT_TRUE(testing::IsWhitePaint(at_th(-69.0f, 2.7f))) << Describe(at_th(-69.0f, 2.7f));
  EXPECT_TRUE(testing::IsAsphalt(at_th(-69.0f, 4.5f))) << Describe(at_th(-69.0f, 4.5f));
  EXPECT_TRUE(testing::IsWhitePaint(at_th(-69.0f, -20.7f))) << Describe(at_th(-69.0f, -20.7f));
  EXPECT_TRUE(testing::IsWhitePaint(at_th(-89.1f, 10.0f))) << Describe(at_th(-89.1f, 10.0f));
  EXPECT_TRUE(testing::IsGrass(at_th(-100.0f, 0.0f + 40.0f))) << Describe(at_th(-100.0f, 40.0f));
}

TEST_F(FrameTest, HelicopterIsWhereItsPositionProjects) {
  const FlightSample s = StateAt(-500.0, 30.0);
  const Camera above = TopDown(-500.0f, 150.0f);
  const Image image = Render(s, above);
  const AircraftPose pose = PoseFromSample(s);
  // Seen from above, the roof at the c.g. (between the rotor hubs) is the grey hull.
  const Rgb roof = PixelOf(image, above, pose.cg_m);
  EXPECT_FALSE(testing::IsGrass(roof)) << Describe(roof);
  EXPECT_TRUE(testing::IsNeutral(roof, 30)) << Describe(roof);
  // Forty metres to either side is the ground around it.
  for (const float z : {-40.0f, 40.0f}) {
    const Rgb ground = PixelOf(image, above, Vec3f(-500.0f, 0.0f, z));
    EXPECT_TRUE(testing::IsGrass(ground)) << z << ": " << Describe(ground);
  }
}

TEST_F(FrameTest, StandardCamerasFrameTheHelicopter) {
  const FlightSample s = StateAt(-1000.0, 100.0);
  const AircraftPose pose = PoseFromSample(s);
  const float aspect = float(kW) / float(kH);
  for (const CameraKind kind : {CameraKind::kSide, CameraKind::kChase, CameraKind::kTower}) {
    const Image image = Render(s, kind);
    const Camera camera = MakeCamera(kind, pose, aspect);
    const Rgb hull = PixelOf(image, camera, pose.cg_m);
    EXPECT_FALSE(testing::IsSky(hull)) << CameraName(kind) << ": " << Describe(hull);
    EXPECT_FALSE(testing::IsGrass(hull)) << CameraName(kind) << ": " << Describe(hull);
    const Rgb above = PixelOf(image, camera, pose.cg_m + Vec3f(0.0f, 12.0f, 0.0f));
    EXPECT_TRUE(testing::IsSky(above)) << CameraName(kind) << ": " << Describe(above);
  }
}

TEST_F(FrameTest, CockpitSeesTheRunwayAhead) {
  const FlightSample s = StateAt(-400.0, 40.0);
  const Image image = Render(s, CameraKind::kCockpit);
  const Camera camera = MakeCamera(CameraKind::kCockpit, PoseFromSample(s), float(kW) / float(kH));
  const Rgb runway = PixelOf(image, camera, Vec3f(150.0f, 0.03f, -12.0f));
  EXPECT_TRUE(testing::IsAsphalt(runway)) << Describe(runway);
}

TEST_F(FrameTest, SameStateRendersToIdenticalPixels) {
  const FlightSample a = StateAt(-250.0, 25.0, 42.0), b = StateAt(-200.0, 20.0, 44.0);
  const Image first = Render(a, CameraKind::kChase);
  const Image other = Render(b, CameraKind::kChase);
  const Image again = Render(a, CameraKind::kChase);
  EXPECT_TRUE(first.rgba == again.rgba);
  EXPECT_FALSE(first.rgba == other.rgba);
}

TEST_F(FrameTest, RotorsTurnWithTime) {
  const Camera above = TopDown(-500.0f, 60.0f);
  const Image t0 = Render(StateAt(-500.0, 30.0, 10.0), above);
  const Image t1 = Render(StateAt(-500.0, 30.0, 10.1), above);  // position unchanged, time on
  size_t changed = 0;
  for (size_t i = 0; i < t0.rgba.size(); ++i) changed += t0.rgba[i] != t1.rgba[i];
  EXPECT_GT(changed, 100u);
}

// The shadow darkens each ground pixel it covers by one factor, 1 - 0.55 of the encoded
// value (blending works on sRGB-encoded values; haze is negligible here), however many of
// the flattened helicopter's triangles overlap there: a pixel darkened twice (0.45^2 =
// 0.20) is a speckle, which showed at grazing views. The ratio of a frame with the shadow
// to one without, pixel by pixel, cancels the ground's own texture. The helicopter hovers
// 25 m up, above the picture of a camera 4 m up looking along the ground at its shadow.
TEST_F(FrameTest, ShadowDarkensEachPixelOnce) {
  const Vec3f shadow_centre(11.7f, 0.0f, -18.3f);  // 25 m along the sun from (0, 25, 0)
  const Vec3f across = Vec3f(0.733f, 0.0f, 0.467f).normalized();  // normal to the sun's azimuth
  const Camera grazing =
      MakeLookAtCamera(shadow_centre + 20.0f * across + Vec3f(0.0f, 4.0f, 0.0f), shadow_centre,
                       DegToRad(45.0f), float(kW) / float(kH), Vec3f::UnitY());
  const Image shadowed = Render(StateAt(0.0, 25.0), grazing);
  const Image clear = Render(StateAt(-3000.0, 250.0), grazing);
  int once = 0, twice = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double ratio = shadowed.Pixel(x, y)[1] / std::max(1.0, double(clear.Pixel(x, y)[1]));
      once += ratio > 0.38 && ratio < 0.52;
      twice += ratio < 0.30;
    }
  }
  EXPECT_GT(once, 300) << "no shadow in the picture";
  EXPECT_EQ(twice, 0) << "pixels darkened twice (of " << once << " darkened once)";
}

bool IsOrange(const Rgb& c) {
  return c.r > 100 && c.r > c.g + 40 && c.r > c.b + 60;
}

// The windsock, seen from 14 m to starboard at its own height, points along the logged
// wind's W_x and hangs straight down in calm air and in a log without the wind. The middle
// of its middle band (orange) is where the rig puts it, and the mirror image of that point
// about the mast is clear.
TEST_F(FrameTest, WindsockPointsDownwindOrHangsLimp) {
  const WindsockRig rig(LoadAssetModel(VTOL_ASSET_DIR_FOR_TESTS "/airfield.glb"));
  const auto middle_band = [&](double wx) {
    const std::vector<Vec3f> axis = rig.Axis(WindsockShapeIn(wx));
    return Vec3f(0.5f * (axis[2] + axis[3]));
  };
  const Vec3f out = middle_band(9.0), back = middle_band(-9.0), down = middle_band(0.0);
  const float mast_x =
      0.5f * (rig.Axis(WindsockShapeIn(9.0))[0].x() + rig.Axis(WindsockShapeIn(-9.0))[0].x());
  const Vec3f target(mast_x, 4.3f, out.z());
  const Camera beside = MakeLookAtCamera(target + Vec3f(0.0f, 0.0f, 14.0f), target, DegToRad(45.0f),
                                         float(kW) / float(kH));
  FlightSample s = StateAt(-3000.0, 250.0);  // the helicopter out of the picture
  const auto render_in = [&](double wx) {
    s.windsock_wx_mps = wx;
    return Render(s, beside);
  };
  const Image tailwind = render_in(9.0), headwind = render_in(-9.0), calm = render_in(0.0);
  const Image unknown = render_in(std::numeric_limits<double>::quiet_NaN());
  const auto check = [&](const Image& image, const Vec3f& sock, const Vec3f& clear,
                         const char* what) {
    const Rgb on = PixelOf(image, beside, sock), off = PixelOf(image, beside, clear);
    EXPECT_TRUE(IsOrange(on)) << what << ": " << Describe(on);
    EXPECT_FALSE(IsOrange(off)) << what << ": " << Describe(off);
  };
  check(tailwind, out, back, "W_x = +9 m/s");
  check(headwind, back, out, "W_x = -9 m/s");
  check(calm, down, out, "calm");
  EXPECT_FALSE(IsOrange(PixelOf(calm, beside, back)));
  EXPECT_TRUE(unknown.rgba == calm.rgba) << "a log without the wind shows the calm sock";
}

// The overlay's panel gains the wind and gust lines, two lines taller, when the log has
// them; in a small frame its lines close up so that it still ends a margin above the bottom.
TEST(FrameOverlay, WindLinesLengthenThePanel) {
  for (const auto& [width, height] : {std::pair{640, 360}, std::pair{320, 180}}) {
    RendererConfig config;
    config.width_px = width;
    config.height_px = height;
    FrameRenderer renderer(config);
    FlightSample s = StateAt(-1000.0, 100.0);
    Image without, with;
    renderer.Render(s, CameraKind::kChase, nullptr, &without);
    s.wx_mps = -5.0;
    s.wz_mps = 0.4;
    s.gust_x_mps = 1.2;
    s.gust_z_mps = -0.4;
    renderer.Render(s, CameraKind::kChase, nullptr, &with);
    // The panel's layout (overlay.cpp): margin 0.8 text heights; a header and `rows` lines
    // 1.3 text heights apart, or as close as 1.1 to end a margin above the frame's bottom.
    const float text = OverlayTextPx(height), margin = 0.8f * text;
    const float frame_height = static_cast<float>(height);  // (clang 14 captures no bindings)
    const auto bottom = [&](int rows) {
      const float fit = (frame_height - 4.0f * margin) / static_cast<float>(rows + 1);
      const float line = std::clamp(fit, 1.1f * text, 1.3f * text);
      return static_cast<int>(3.0f * margin + line * static_cast<float>(rows + 1));
    };
    const int old_bottom = bottom(10), new_bottom = bottom(12);
    EXPECT_LE(new_bottom, height - static_cast<int>(margin)) << width << "x" << height;
    const auto sum = [](const Rgb& c) { return c.r + c.g + c.b; };
    const int x = static_cast<int>(1.5f * margin);  // inside the panel, left of its text
    const int y = (old_bottom + new_bottom) / 2;
    EXPECT_LT(sum(PixelAt(with, x, y)), 0.7 * sum(PixelAt(without, x, y)))
        << width << "x" << height << ": " << Describe(PixelAt(with, x, y)) << " vs "
        << Describe(PixelAt(without, x, y));
    const int below = new_bottom + 3;
    EXPECT_GE(sum(PixelAt(with, x, below)), 0.9 * sum(PixelAt(without, x, below)))
        << width << "x" << height;
  }
}

TEST(FrameRendererErrors, MissingAssetIsAClearError) {
  testing::ScratchDir empty;
  RendererConfig config;
  config.width_px = 64;
  config.height_px = 64;
  config.asset_dir = empty.path();
  try {
    FrameRenderer renderer(config);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("helicopter.glb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtol::render
