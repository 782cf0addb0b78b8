// Test helpers: shapes read from the renderer's own model files (helicopter.glb,
// airfield.glb) for checks of what a camera sees, computed from the data the renderer draws.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "render/asset_model.h"
#include "render/math.h"

namespace vtol::render::testing {

struct Box {
  Vec3f lo = Vec3f::Constant(std::numeric_limits<float>::max());
  Vec3f hi = Vec3f::Constant(-std::numeric_limits<float>::max());
  void Add(const Vec3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Corner c (0..7): bit 0 picks the high x, bit 1 the high y, bit 2 the high z.
  Vec3f Corner(int c) const {
    return Vec3f((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
  }
};

// Each node's transform into model space (parents come first in ModelData::nodes).
inline std::vector<Mat4f> NodeToModel(const ModelData& model) {
  std::vector<Mat4f> to_model(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const NodeData& node = model.nodes[i];
    to_model[i] = node.parent < 0 ? node.local
                                  : Mat4f(to_model[static_cast<size_t>(node.parent)] * node.local);
  }
  return to_model;
}

inline Vec3f Transform(const Mat4f& m, const float* p) {
  return (m * Vec4f(p[0], p[1], p[2], 1.0f)).head<3>();
}

// The helicopter as helicopter.glb has it, in model space (origin at the c.g.): the box
// around every vertex, and the rims of its rotor discs (each hub +- the blades' radius
// along the body's x and z).
struct HelicopterShape {
  Box box;
  std::vector<Vec3f> rotor_rim;
};

inline HelicopterShape LoadHelicopterShape(const std::filesystem::path& asset_dir) {
  const ModelData model = LoadAssetModel(asset_dir / "helicopter.glb");
  const std::vector<Mat4f> to_model = NodeToModel(model);
  HelicopterShape shape;
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (const unsigned m : model.nodes[n].meshes) {
      const MeshData& mesh = model.meshes[m];
      for (size_t v = 0; v + 2 < mesh.positions.size(); v += 3) {
        shape.box.Add(Transform(to_model[n], &mesh.positions[v]));
      }
    }
  }
  for (const char* rotor : {"rotor_fwd", "rotor_aft"}) {
    const int node = model.FindNode(rotor);
    EXPECT_GE(node, 0) << rotor;
    if (node < 0) continue;
    float radius_m = 0.0f;
    for (const unsigned m : model.nodes[static_cast<size_t>(node)].meshes) {
      const std::vector<float>& p = model.meshes[m].positions;
      for (size_t v = 0; v + 2 < p.size(); v += 3) {
        radius_m = std::max(radius_m, std::hypot(p[v], p[v + 2]));
      }
    }
    const Mat4f& hub = to_model[static_cast<size_t>(node)];
    for (const Vec3f& rim : {Vec3f(radius_m, 0.0f, 0.0f), Vec3f(-radius_m, 0.0f, 0.0f),
                             Vec3f(0.0f, 0.0f, radius_m), Vec3f(0.0f, 0.0f, -radius_m)}) {
      shape.rotor_rim.push_back(Transform(hub, rim.data()));
    }
  }
  return shape;
}

}  // namespace vtol::render::testing
