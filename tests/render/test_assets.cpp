#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "render/asset_model.h"
#include "render/scene_programs.h"
#include "test_util.h"

namespace vtol::render {
namespace {

const std::filesystem::path kAssets = VTOL_ASSET_DIR_FOR_TESTS;

std::string Bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Assets, CommittedFilesAreWhatTheGeneratorWrites) {
  testing::ScratchDir dir;
  const std::string command = std::string(MAKE_ASSETS_EXE) + " " + dir.path().string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (const char* name : {"helicopter.glb", "airfield.glb"}) {
    EXPECT_TRUE(Bytes(dir / name) == Bytes(kAssets / name))
        << name << " is stale: rerun make_assets assets/ and commit";
  }
}

// Each material is drawn with the shader code its look needs, and no more (llvmpipe pays
// for every branch a shader holds, taken or not).
TEST(Assets, MaterialsGetTheShaderVariantTheirLookNeeds) {
  const ModelData airfield = LoadAssetModel(kAssets / "airfield.glb");
  const ModelData helicopter = LoadAssetModel(kAssets / "helicopter.glb");
  const auto features = [](const ModelData& model, const std::string& name) {
    for (const MaterialData& m : model.materials) {
      if (m.name == name) return SceneFeatures(m);
    }
    ADD_FAILURE() << "no material " << name;
    return ~0u;
  };
  EXPECT_EQ(features(airfield, "grass"), kTerrainDetail);
  EXPECT_EQ(features(airfield, "asphalt"), kPavementDetail);
  EXPECT_EQ(features(airfield, "paint_white"), 0u);      // matte, plain
  EXPECT_EQ(features(airfield, "windsock_orange"), 0u);  // fabric
  EXPECT_EQ(features(airfield, "light_approach"), kEmissive | kGlossy);
  EXPECT_EQ(features(helicopter, "rotor_blur"), kTwoSided);
  EXPECT_EQ(features(helicopter, "paint"), kGlossy);
}

int CountMaterialTriangles(const ModelData& model, int node, const std::string& material) {
  int n = 0;
  for (const unsigned m : model.nodes[static_cast<size_t>(node)].meshes) {
    if (model.materials[model.meshes[m].material].name == material) {
      n += static_cast<int>(model.meshes[m].indices.size() / 3);
    }
  }
  return n;
}

TEST(Assets, HelicopterHasTwoThreeBladedRotorsOnPylons) {
  const ModelData heli = LoadAssetModel(kAssets / "helicopter.glb");
  const int fwd = heli.FindNode("rotor_fwd"), aft = heli.FindNode("rotor_aft");
  ASSERT_GE(fwd, 0);
  ASSERT_GE(aft, 0);
  // Each blade tip is a box of 12 triangles.
  EXPECT_EQ(CountMaterialTriangles(heli, fwd, "blade_tip"), 3 * 12);
  EXPECT_EQ(CountMaterialTriangles(heli, aft, "blade_tip"), 3 * 12);
  const Vec3f hub_fwd = heli.nodes[static_cast<size_t>(fwd)].local.block<3, 1>(0, 3);
  const Vec3f hub_aft = heli.nodes[static_cast<size_t>(aft)].local.block<3, 1>(0, 3);
  EXPECT_NEAR(hub_fwd.x() - hub_aft.x(), 9.8f, 0.5f);  // tandem, overlapping 15.2 m discs
  EXPECT_GT(hub_aft.y(), hub_fwd.y());                 // the aft rotor above the forward one
}

TEST(Assets, AirfieldHasRunwayMarkingsLightsAndTerrain) {
  const ModelData field = LoadAssetModel(kAssets / "airfield.glb");
  for (const char* name :
       {"grass", "asphalt", "paint_white", "light_approach", "light_green", "conifer", "hangar"}) {
    bool found = false;
    for (const MaterialData& m : field.materials) found = found || m.name == name;
    EXPECT_TRUE(found) << name;
  }
  EXPECT_GT(field.nodes.size(), 500u);  // tree instances
}

// The terrain shader takes the ground's normal to be straight up (shaders.cpp,
// TERRAIN_DETAIL) rather than interpolating it: so every "grass" triangle must be level.
TEST(Assets, TheGrassIsLevelAndFacesUp) {
  const ModelData field = LoadAssetModel(kAssets / "airfield.glb");
  size_t vertices = 0;
  for (const MeshData& mesh : field.meshes) {
    if (field.materials[mesh.material].name != "grass") continue;
    for (size_t i = 0; i + 2 < mesh.normals.size(); i += 3) {
      EXPECT_EQ(Vec3f(mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]), Vec3f::UnitY());
      EXPECT_EQ(mesh.positions[i + 1], mesh.positions[1]);  // one height
      ++vertices;
    }
  }
  EXPECT_GT(vertices, 500u);
}

// Beside the runway, clear of its shoulder, past the threshold (x = -90 m) and short of the
// touchdown point: where the side camera sees it over the threshold and at the hover.
TEST(Assets, AirfieldHasAWindsockBesideTheRunwayNearTheThreshold) {
  const ModelData field = LoadAssetModel(kAssets / "airfield.glb");
  const int windsock = field.FindNode("windsock");
  ASSERT_GE(windsock, 0);
  EXPECT_EQ(field.nodes[static_cast<size_t>(windsock)].parent, 0);  // placed in the airfield
  const Vec3f foot = field.nodes[static_cast<size_t>(windsock)].local.block<3, 1>(0, 3);
  EXPECT_GT(foot.x(), -90.0f);
  EXPECT_LT(foot.x(), 0.0f);
  EXPECT_LT(foot.z(), -30.0f);  // port, the tower's side, beyond the shoulder
  EXPECT_FLOAT_EQ(foot.y(), 0.0f);
  for (const char* name :
       {"windsock_swivel", "windsock_band_0", "windsock_band_4", "windsock_tail"}) {
    const int node = field.FindNode(name);
    ASSERT_GE(node, 0) << name;
    EXPECT_EQ(field.nodes[static_cast<size_t>(node)].parent, windsock) << name;
  }
  EXPECT_GT(CountMaterialTriangles(field, field.FindNode("windsock_band_0"), "windsock_orange"), 0);
  EXPECT_GT(CountMaterialTriangles(field, field.FindNode("windsock_band_1"), "windsock_white"), 0);
}

}  // namespace
}  // namespace vtol::render
