// The tracking cameras (tower, approach) over a whole approach, from 3.5 km out and 250 m up
// to touchdown: each frame aims at the c.g., shows the helicopter a readable size and
// whole, stays upright above the ground, pans smoothly, and sees the aircraft past every
// tree and building of the airfield model the renderer draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model_geometry.h"
#include "render/asset_model.h"
#include "render/camera.h"
#include "synthetic_log.h"

namespace vtol::render {
namespace {

using testing::Box;
using testing::NodeToModel;
using testing::Transform;

const std::filesystem::path kAssets = VTOL_ASSET_DIR_FOR_TESTS;
constexpr int kW = 1280, kH = 720;
// Readable: the rotor span (the longest line between points on the two rotor discs' rims)
// at least this many pixels at 1280 x 720, seen end-on or broadside.
constexpr float kMinRotorSpan_px = 80.0f;
// A cameraman's pan: what a tracking head follows without a jump between frames.
constexpr float kMaxPanRate_deg_per_s = 20.0f;

// Bounding volumes of what stands on the airfield, from airfield.glb: a small mesh
// instance (a tree, a windsock part) is one box; a large one (the merged buildings, lights,
// runway) is split into a box per triangle, so that a farmhouse's box does not span the
// country. Flat ground layers (terrain, asphalt, paint: nothing rising 0.1 m) hide nothing
// from an eye above them and are left out. The windsock's bands swing in the wind about
// their hinges: their boxes grow by the sock's length.
std::vector<Box> ObstacleBoxes(const ModelData& airfield) {
  constexpr float kSmall_m = 50.0f, kFlat_m = 0.1f, kSockLength_m = 3.66f;
  const std::vector<Mat4f> to_model = NodeToModel(airfield);
  std::vector<Box> boxes;
  for (size_t n = 0; n < airfield.nodes.size(); ++n) {
    for (const unsigned m : airfield.nodes[n].meshes) {
      const MeshData& mesh = airfield.meshes[m];
      Box instance;
      for (size_t v = 0; v + 2 < mesh.positions.size(); v += 3) {
        instance.Add(Transform(to_model[n], &mesh.positions[v]));
      }
      if (instance.hi.y() < kFlat_m) continue;
      if ((instance.hi - instance.lo).maxCoeff() < kSmall_m) {
        if (airfield.nodes[n].name.rfind("windsock_band", 0) == 0) {
          instance.lo -= Vec3f::Constant(kSockLength_m);
          instance.hi += Vec3f::Constant(kSockLength_m);
        }
        boxes.push_back(instance);
        continue;
      }
      for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        Box triangle;
        for (size_t k = 0; k < 3; ++k) {
          triangle.Add(Transform(to_model[n], &mesh.positions[3 * size_t{mesh.indices[i + k]}]));
        }
        if (triangle.hi.y() >= kFlat_m) boxes.push_back(triangle);
      }
    }
  }
  return boxes;
}

// Whether the segment a-b passes through the box (slab test).
bool SegmentHits(const Vec3f& a, const Vec3f& b, const testing::Box& box) {
  float t0 = 0.0f, t1 = 1.0f;
  for (int axis = 0; axis < 3; ++axis) {
    const float d = b[axis] - a[axis];
    if (std::abs(d) < 1e-9f) {
      if (a[axis] < box.lo[axis] || a[axis] > box.hi[axis]) return false;
      continue;
    }
    float enter = (box.lo[axis] - a[axis]) / d, leave = (box.hi[axis] - a[axis]) / d;
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

Vec3f Forward(const Camera& camera) {
  return -camera.view.block<1, 3>(2, 0).transpose();
}

class TrackingCameras : public ::testing::TestWithParam<CameraKind> {};

TEST_P(TrackingCameras, KeepTheHelicopterCentredReadableWholeAndInSightOverTheApproach) {
  const CameraKind kind = GetParam();
  const testing::HelicopterShape shape = testing::LoadHelicopterShape(kAssets);
  ASSERT_EQ(shape.rotor_rim.size(), 8u);
  const std::vector<Box> obstacles = ObstacleBoxes(LoadAssetModel(kAssets / "airfield.glb"));
  ASSERT_GT(obstacles.size(), 1000u);  // the trees at least
  const FlightLog log = MakeSyntheticApproach(0.0, 0.5);
  ASSERT_NEAR(log.x_m.front(), -3500.0, 1.0);
  ASSERT_GT(log.x_m.back(), -1.0);  // touchdown

  float min_span_px = std::numeric_limits<float>::max(), max_span_px = 0.0f;
  std::optional<Vec3f> last_forward;
  for (size_t i = 0; i < log.t_s.size(); ++i) {
    const AircraftPose pose = PoseFromSample(SampleAt(log, log.t_s[i]));
    const Camera camera = MakeCamera(kind, pose, float(kW) / float(kH));
    const std::string at = CameraName(kind) + " at x = " + std::to_string(log.x_m[i]) +
                           " m, h = " + std::to_string(log.h_m[i]) + " m";
    // Aimed at the c.g.
    const std::optional<Vec2f> cg = camera.ProjectToPixel(pose.cg_m, kW, kH);
    ASSERT_TRUE(cg) << at;
    EXPECT_NEAR(cg->x(), kW / 2.0f, 0.5f) << at;
    EXPECT_NEAR(cg->y(), kH / 2.0f, 0.5f) << at;
    // Readable: the rotor span on the screen.
    const Mat4f to_world = pose.ModelToWorld();
    std::vector<Vec2f> rim_px;
    for (const Vec3f& p : shape.rotor_rim) {
      const std::optional<Vec2f> px = camera.ProjectToPixel(Transform(to_world, p.data()), kW, kH);
      ASSERT_TRUE(px) << at;
      rim_px.push_back(*px);
    }
    float span_px = 0.0f;
    for (const Vec2f& a : rim_px) {
      for (const Vec2f& b : rim_px) span_px = std::max(span_px, (a - b).norm());
    }
    EXPECT_GE(span_px, kMinRotorSpan_px) << at;
    min_span_px = std::min(min_span_px, span_px);
    max_span_px = std::max(max_span_px, span_px);
    // Whole: every corner of its bounding box in the picture.
    for (int c = 0; c < 8; ++c) {
      const Vec3f corner = shape.box.Corner(c);
      const std::optional<Vec2f> px =
          camera.ProjectToPixel(Transform(to_world, corner.data()), kW, kH);
      ASSERT_TRUE(px) << at;
      EXPECT_TRUE(px->x() >= 0.0f && px->x() <= kW && px->y() >= 0.0f && px->y() <= kH)
          << at << ": corner " << c << " at (" << px->x() << ", " << px->y() << ")";
    }
    // Above the ground, upright (the picture's up has a positive world Y: never rolled
    // over or looking back past the vertical), and a smooth pan.
    EXPECT_GT(camera.eye_m.y(), 1.0f) << at;
    EXPECT_GT(camera.view(1, 1), 0.5f) << at;
    const Vec3f forward = Forward(camera);
    if (last_forward) {
      const float turn_deg =
          std::acos(std::clamp(forward.dot(*last_forward), -1.0f, 1.0f)) * 180.0f / kPi;
      EXPECT_LE(turn_deg / float(log.t_s[i] - log.t_s[i - 1]), kMaxPanRate_deg_per_s) << at;
    }
    last_forward = forward;
    // In sight: the line from the eye to the c.g. clears every tree and object.
    const auto blocking = std::find_if(obstacles.begin(), obstacles.end(), [&](const Box& box) {
      // The tower's eye is in its cab: the cab's walls, seen from inside, are not drawn.
      const bool around_eye = (camera.eye_m.array() >= box.lo.array()).all() &&
                              (camera.eye_m.array() <= box.hi.array()).all();
      return !around_eye && SegmentHits(camera.eye_m, pose.cg_m, box);
    });
    EXPECT_TRUE(blocking == obstacles.end())
        << at << ": behind the object in (" << blocking->lo.transpose() << ")-("
        << blocking->hi.transpose() << ")";
  }
  std::cout << CameraName(kind) << ": rotor span " << min_span_px << " to " << max_span_px
            << " px at " << kW << " x " << kH << "\n";
}

INSTANTIATE_TEST_SUITE_P(TowerAndApproach, TrackingCameras,
                         ::testing::Values(CameraKind::kTower, CameraKind::kApproach),
                         [](const ::testing::TestParamInfo<CameraKind>& param) {
                           return CameraName(param.param);
                         });

}  // namespace
}  // namespace vtol::render
