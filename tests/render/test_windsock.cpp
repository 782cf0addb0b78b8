// The windsock's pose as a function of the logged wind alone: limp in calm air and when the
// log has no wind, straight out from 15 kt, pointing downwind; and where the airfield
// model's rig puts the sock's axis for it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/asset_model.h"
#include "render/error.h"
#include "render/windsock.h"

namespace vtol::render {
namespace {

constexpr float kStraightDown = 0.5f * kPi;
constexpr float kSockLength_m = 3.66f;  // FAA L-807 (render/assetgen/windsock.cpp)
constexpr float kHinge_m = 6.096f;      // 20 ft, where vtolsim takes the windsock's wind

ModelData Airfield() {
  return LoadAssetModel(VTOL_ASSET_DIR_FOR_TESTS "/airfield.glb");
}

// The model transform of the node named `name` (parents come before their children).
Mat4f Modelled(const ModelData& model, const std::string& name) {
  Mat4f m = Mat4f::Identity();
  for (int i = model.FindNode(name); i >= 0; i = model.nodes[static_cast<size_t>(i)].parent) {
    m = model.nodes[static_cast<size_t>(i)].local * m;
  }
  return m;
}

TEST(WindsockShape, HangsLimpInCalmAirAndWhenTheWindIsUnknown) {
  for (const double wx : {0.0, -0.0, std::numeric_limits<double>::quiet_NaN()}) {
    const WindsockShape shape = WindsockShapeIn(wx);
    for (const float droop : shape.droop_rad) EXPECT_FLOAT_EQ(droop, kStraightDown) << wx;
  }
}

TEST(WindsockShape, FliesStraightOutFrom15KnotsPointingDownwind) {
  for (const double speed : {7.72, 7.8, 20.0}) {
    const WindsockShape tail = WindsockShapeIn(speed), head = WindsockShapeIn(-speed);
    EXPECT_EQ(tail.heading, 1.0f);  // W_x > 0 blows toward +x: the sock points along +x
    EXPECT_EQ(head.heading, -1.0f);
    for (size_t i = 0; i < kWindsockBands; ++i) {
      EXPECT_FLOAT_EQ(tail.droop_rad[i], 0.0f) << speed << " band " << i;
      EXPECT_FLOAT_EQ(head.droop_rad[i], 0.0f) << speed << " band " << i;
    }
  }
}

TEST(WindsockShape, DroopsLessAsTheWindRisesAndMoreTowardTheTail) {
  // Half of 15 kt fills the mouth half-way: 45 deg; the tail sags half as much again.
  const WindsockShape half = WindsockShapeIn(-0.5 * kWindsockFullWind_mps);
  EXPECT_NEAR(half.droop_rad.front(), 0.25f * kPi, 1e-6f);
  EXPECT_NEAR(half.droop_rad.back(), std::min(kStraightDown, 1.5f * 0.25f * kPi), 1e-6f);
  for (size_t i = 1; i < kWindsockBands; ++i) {
    EXPECT_GT(half.droop_rad[i], half.droop_rad[i - 1]) << "band " << i;
  }
  float before[kWindsockBands];
  for (size_t i = 0; i < kWindsockBands; ++i) before[i] = kStraightDown;
  for (double speed = 0.5; speed <= 8.0; speed += 0.5) {
    const WindsockShape shape = WindsockShapeIn(speed);
    EXPECT_EQ(shape.droop_rad, WindsockShapeIn(-speed).droop_rad) << speed;  // either way
    for (size_t i = 0; i < kWindsockBands; ++i) {
      EXPECT_LE(shape.droop_rad[i], before[i]) << speed << " band " << i;
      EXPECT_GE(shape.droop_rad[i], 0.0f);
      before[i] = shape.droop_rad[i];
    }
  }
  EXPECT_LT(WindsockShapeIn(0.5).droop_rad.front(), kStraightDown);  // a breath lifts it
}

TEST(WindsockRig, HangsTheAxisStraightDownWhenLimp) {
  const WindsockRig rig(Airfield());
  const std::vector<Vec3f> axis = rig.Axis(WindsockShapeIn(0.0));
  ASSERT_EQ(axis.size(), static_cast<size_t>(kWindsockBands + 1));
  EXPECT_NEAR(axis.front().y(), kHinge_m, 1e-3f);
  for (size_t i = 1; i < axis.size(); ++i) {
    EXPECT_NEAR(axis[i].x(), axis.front().x(), 1e-4f) << i;
    EXPECT_NEAR(axis[i].z(), axis.front().z(), 1e-4f) << i;
    EXPECT_LT(axis[i].y(), axis[i - 1].y()) << i;
  }
  EXPECT_NEAR(axis.front().y() - axis.back().y(), kSockLength_m, 1e-3f);
  EXPECT_GT(axis.back().y(), 2.0f);  // clear of the grass
}

TEST(WindsockRig, PointsTheAxisDownwindWhenItFliesStraightOut) {
  const WindsockRig rig(Airfield());
  const std::vector<Vec3f> tail = rig.Axis(WindsockShapeIn(9.0));
  const std::vector<Vec3f> head = rig.Axis(WindsockShapeIn(-9.0));
  for (size_t i = 0; i < tail.size(); ++i) {
    EXPECT_NEAR(tail[i].y(), kHinge_m, 1e-3f) << i;
    EXPECT_NEAR(head[i].y(), kHinge_m, 1e-3f) << i;
    EXPECT_NEAR(tail[i].z(), head[i].z(), 1e-4f) << i;  // in the vertical plane of x
    if (i > 0) {
      EXPECT_GT(tail[i].x(), tail[i - 1].x()) << i;
      EXPECT_LT(head[i].x(), head[i - 1].x()) << i;
    }
  }
  EXPECT_NEAR(tail.back().x() - tail.front().x(), kSockLength_m, 1e-3f);
  // The swivel turns about the mast: the two poses mirror each other about its axis.
  const float mast_x = 0.5f * (tail.front().x() + head.front().x());
  EXPECT_NEAR(tail.back().x() - mast_x, mast_x - head.back().x(), 1e-3f);
  EXPECT_GT(tail.front().x() - mast_x, 0.4f);  // the mouth clear of the mast
}

// What the renderer draws, the nodes moved by NodeTransforms, is the axis Axis gives.
TEST(WindsockRig, NodeTransformsMoveEachBandOntoTheAxis) {
  const ModelData airfield = Airfield();
  const WindsockRig rig(airfield);
  const std::vector<std::string> nodes = WindsockRig::MovingNodes();
  ASSERT_EQ(nodes.size(), static_cast<size_t>(kWindsockBands + 1));
  for (const double wx : {0.0, 2.0, -5.0, 9.0}) {
    const WindsockShape shape = WindsockShapeIn(wx);
    const std::vector<Mat4f> transforms = rig.NodeTransforms(shape);
    const std::vector<Vec3f> axis = rig.Axis(shape);
    ASSERT_EQ(transforms.size(), nodes.size());
    for (size_t b = 0; b < kWindsockBands; ++b) {
      const Mat4f drawn = Modelled(airfield, nodes[b + 1]) * transforms[b + 1];
      // The band's hinge (its origin) and a point along it, on its axis.
      const Vec3f hinge = drawn.block<3, 1>(0, 3);
      EXPECT_LT((hinge - axis[b]).norm(), 1e-3f) << wx << " band " << b;
      const Vec3f along = drawn.block<3, 1>(0, 0);
      const Vec3f expected = (axis[b + 1] - axis[b]).normalized();
      EXPECT_LT((along - expected).norm(), 1e-3f) << wx << " band " << b;
    }
  }
}

TEST(WindsockRig, AModelWithoutItsNodesIsAClearError) {
  ModelData model;
  model.source = "bare.glb";
  model.nodes.push_back({"root", Mat4f::Identity(), -1, {}});
  try {
    WindsockRig rig(model);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bare.glb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("windsock_swivel"), std::string::npos) << e.what();
  }
  // Hinges that are not in a line along +x from the swivel.
  for (const std::string& name : WindsockRig::MovingNodes()) {
    model.nodes.push_back({name, Translation(Vec3f(0.0f, 6.0f, 0.0f)), 0, {}});
  }
  model.nodes.push_back({"windsock_tail", Translation(Vec3f(1.0f, 6.0f, 0.0f)), 0, {}});
  EXPECT_THROW(WindsockRig{model}, Error);
}

}  // namespace
}  // namespace vtol::render
