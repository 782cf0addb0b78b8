// Levels of detail (gpu_model.h): which level a node belongs to, which is drawn at what
// size on the screen, the airfield's trees and their far meshes, and GpuModel::Draw
// choosing between them by the distance to a batch's nearest point.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "model_geometry.h"
#include "render/asset_model.h"
#include "render/gl_context.h"
#include "render/gpu_model.h"
#include "render/scene_programs.h"

namespace vtol::render {
namespace {

const std::filesystem::path kAssets = VTOL_ASSET_DIR_FOR_TESTS;

TEST(LevelsOfDetail, TheNodeNameSuffixNamesTheLevel) {
  EXPECT_EQ(LodOfNodeName("tree@near"), Lod::kNear);
  EXPECT_EQ(LodOfNodeName("tree@far"), Lod::kFar);
  EXPECT_EQ(LodOfNodeName("@far"), Lod::kFar);
  EXPECT_EQ(LodOfNodeName("tree"), Lod::kAlways);
  EXPECT_EQ(LodOfNodeName("tree@nearby"), Lod::kAlways);
  EXPECT_EQ(LodOfNodeName("far"), Lod::kAlways);
  EXPECT_EQ(LodOfNodeName(""), Lod::kAlways);
}

// At every size on the screen exactly one of the two levels is drawn, the near one where a
// metre spans kFarLodBelowPxPerM pixels or more; a node without a level always is.
TEST(LevelsOfDetail, ExactlyOneLevelIsDrawnAtEverySize) {
  for (float px_per_m = 1e-4f; px_per_m < 1e4f; px_per_m *= 1.1f) {
    const bool near = LodDrawn(Lod::kNear, px_per_m), far = LodDrawn(Lod::kFar, px_per_m);
    EXPECT_NE(near, far) << px_per_m;
    EXPECT_EQ(near, px_per_m >= kFarLodBelowPxPerM) << px_per_m;
    EXPECT_TRUE(LodDrawn(Lod::kAlways, px_per_m));
  }
  EXPECT_TRUE(LodDrawn(Lod::kNear, kFarLodBelowPxPerM));
  EXPECT_FALSE(LodDrawn(Lod::kFar, kFarLodBelowPxPerM));
}

struct Extent {
  testing::Box box;  // in the node's own frame
  size_t triangles = 0;
  std::set<std::string> materials;
};

Extent ExtentOf(const ModelData& model, const NodeData& node) {
  Extent e;
  for (const unsigned m : node.meshes) {
    const MeshData& mesh = model.meshes[m];
    for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
      e.box.Add(Vec3f(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]));
    }
    e.triangles += mesh.indices.size() / 3;
    e.materials.insert(model.materials[mesh.material].name);
  }
  return e;
}

// Every tree of the airfield places a near and a far level of the same kind and outline,
// the far one in at most a third of the triangles and without the trunk (under a pixel
// wide where it is drawn).
TEST(LevelsOfDetail, EveryAirfieldTreeHasAFarMeshOfTheSameOutline) {
  const ModelData field = LoadAssetModel(kAssets / "airfield.glb");
  std::map<int, std::vector<int>> children;
  for (size_t i = 0; i < field.nodes.size(); ++i) {
    children[field.nodes[i].parent].push_back(static_cast<int>(i));
  }
  size_t trees = 0;
  for (size_t i = 0; i < field.nodes.size(); ++i) {
    if (field.nodes[i].name != "tree") continue;
    ++trees;
    const std::vector<int>& levels = children[static_cast<int>(i)];
    ASSERT_EQ(levels.size(), 2u) << "tree " << i;
    const NodeData& near = field.nodes[static_cast<size_t>(levels[0])];
    const NodeData& far = field.nodes[static_cast<size_t>(levels[1])];
    ASSERT_EQ(near.name, "tree@near");
    ASSERT_EQ(far.name, "tree@far");
    EXPECT_TRUE(field.nodes[i].meshes.empty());
    const Extent n = ExtentOf(field, near), f = ExtentOf(field, far);
    EXPECT_LE(3 * f.triangles, n.triangles) << "tree " << i;
    std::set<std::string> crown = n.materials;
    crown.erase("bark");
    EXPECT_EQ(f.materials, crown) << "tree " << i;
    // The same height and spread, to a tenth of the near mesh's.
    const Vec3f n_size = n.box.hi - n.box.lo, f_size = f.box.hi - f.box.lo;
    EXPECT_NEAR(f.box.hi.y(), n.box.hi.y(), 0.1f * n_size.y()) << "tree " << i;
    EXPECT_NEAR(std::max(f_size.x(), f_size.z()), std::max(n_size.x(), n_size.z()),
                0.1f * std::max(n_size.x(), n_size.z()))
        << "tree " << i;
  }
  EXPECT_GT(trees, 1500u);
}

// One quad "thing@near" (2 triangles, a 2 m square) above one triangle "thing@far", 100 m
// in front of a camera at the origin looking down -z.
ModelData TwoLevelModel() {
  ModelData model;
  model.source = "two levels";
  model.materials.push_back(MaterialData{});
  MeshData quad;
  quad.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  quad.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  quad.indices = {0, 1, 2, 0, 2, 3};
  MeshData triangle = quad;
  triangle.indices = {0, 1, 2};
  model.meshes = {quad, triangle};
  NodeData root, near, far;
  root.name = "thing";
  root.local.block<3, 1>(0, 3) = Vec3f(0.0f, 0.0f, -100.0f);
  near.name = "thing@near";
  near.parent = 0;
  near.meshes = {0};
  far.name = "thing@far";
  far.parent = 0;
  far.meshes = {1};
  model.nodes = {root, near, far};
  return model;
}

TEST(LevelsOfDetail, DrawChoosesTheLevelByTheDistanceToTheNearestPoint) {
  GlContext context;
  const GpuModel model(TwoLevelModel(), {});
  ScenePrograms programs(model.scene_variants());
  programs.BeginFrame([](const ShaderProgram&) {});
  const GpuModel::ProgramFor program_for = [&](unsigned f) -> const ShaderProgram& {
    return programs.Use(f);
  };
  const auto drawn = [&](float px_per_m_at_1m, const Vec3f& eye) {
    DrawView view;
    view.view_projection = PerspectiveReversedZ(DegToRad(45.0f), 1.0f, 0.1f) *
                           LookAt(eye, eye - Vec3f::UnitZ(), Vec3f::UnitY());
    view.eye_m = eye;
    view.px_per_m_at_1m = px_per_m_at_1m;
    return model.Draw(program_for, Mat4f::Identity(), {}, DrawPass::kOpaque, &view);
  };
  // The nearest point is 100 m away: a metre spans px_per_m_at_1m / 100 pixels.
  EXPECT_EQ(drawn(100.0f * kFarLodBelowPxPerM * 1.01f, Vec3f::Zero()), 2u);
  EXPECT_EQ(drawn(100.0f * kFarLodBelowPxPerM * 0.99f, Vec3f::Zero()), 1u);
  // The box's nearest point decides, not its centre: from 5 m to the side the nearest
  // point is 100.08 m away and the centre 100.125 m.
  EXPECT_EQ(drawn(100.1f * kFarLodBelowPxPerM, Vec3f(5.0f, 0.0f, 0.0f)), 2u);
  EXPECT_EQ(drawn(100.05f * kFarLodBelowPxPerM, Vec3f(5.0f, 0.0f, 0.0f)), 1u);
  EXPECT_EQ(drawn(kFarLodBelowPxPerM, Vec3f(0.0f, 0.0f, -99.5f)), 2u);  // 0.5 m in front
  // Looking away from it: neither level.
  DrawView behind;
  behind.view_projection = PerspectiveReversedZ(DegToRad(45.0f), 1.0f, 0.1f) *
                           LookAt(Vec3f::Zero(), Vec3f::UnitZ(), Vec3f::UnitY());
  EXPECT_EQ(model.Draw(program_for, Mat4f::Identity(), {}, DrawPass::kOpaque, &behind), 0u);
  // Without a view: the near level.
  EXPECT_EQ(model.Draw(program_for, Mat4f::Identity(), {}, DrawPass::kOpaque), 2u);
  programs.EndFrame();
}

}  // namespace
}  // namespace vtol::render
