#include "render/gpu_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include "render/error.h"
#include "render/scene_programs.h"

namespace vtol::render {
namespace {

// Interleaved vertex: position then normal.
struct CpuBatch {
  std::vector<float> vertices;
  std::vector<unsigned> indices;
};

void Append(const MeshData& mesh, const Mat4f& transform, CpuBatch* batch) {
  const Mat3f normal_matrix = transform.block<3, 3>(0, 0).inverse().transpose();
  const auto base = static_cast<unsigned>(batch->vertices.size() / 6);
  const size_t count = mesh.positions.size() / 3;
  for (size_t i = 0; i < count; ++i) {
    const Vec4f p = transform * Vec4f(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                                      mesh.positions[3 * i + 2], 1.0f);
    const Vec3f n = (normal_matrix *
                     Vec3f(mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]))
                        .normalized();
    batch->vertices.insert(batch->vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  for (const unsigned index : mesh.indices) batch->indices.push_back(base + index);
}

constexpr float kCell_m = 1000.0f;  // ground cells of static geometry, for culling

}  // namespace

Lod LodOfNodeName(const std::string& name) {
  const auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with("@near")) return Lod::kNear;
  if (ends_with("@far")) return Lod::kFar;
  return Lod::kAlways;
}

bool LodDrawn(Lod lod, float px_per_m) {
  switch (lod) {
    case Lod::kNear:
      return px_per_m >= kFarLodBelowPxPerM;
    case Lod::kFar:
      return px_per_m < kFarLodBelowPxPerM;
    case Lod::kAlways:
      break;
  }
  return true;
}

bool GpuModel::Drawn(const Mat4f& model_to_world, const Batch& batch, const DrawView& view) {
  if (OutsideFrustum(view.view_projection * model_to_world, batch)) return false;
  if (batch.lod == Lod::kAlways) return true;
  // The distance from the eye to the nearest point of the box, in the box's frame (model
  // transforms are rigid: scale is baked at load).
  const Vec4f eye =
      model_to_world.inverse() * Vec4f(view.eye_m.x(), view.eye_m.y(), view.eye_m.z(), 1.0f);
  const Vec3f e = eye.head<3>();
  const float distance_m = (e - e.cwiseMax(batch.box_min).cwiseMin(batch.box_max)).norm();
  return LodDrawn(batch.lod, view.px_per_m_at_1m / std::max(distance_m, 1e-3f));
}

// True when every corner of the batch's box is beyond one and the same clip plane.
bool GpuModel::OutsideFrustum(const Mat4f& clip_from_model, const Batch& batch) {
  int outside[5] = {0, 0, 0, 0, 0};  // left, right, bottom, top, behind the eye
  for (int corner = 0; corner < 8; ++corner) {
    const Vec4f p(corner & 1 ? batch.box_max.x() : batch.box_min.x(),
                  corner & 2 ? batch.box_max.y() : batch.box_min.y(),
                  corner & 4 ? batch.box_max.z() : batch.box_min.z(), 1.0f);
    const Vec4f c = clip_from_model * p;
    outside[0] += c.x() < -c.w();
    outside[1] += c.x() > c.w();
    outside[2] += c.y() < -c.w();
    outside[3] += c.y() > c.w();
    outside[4] += c.w() <= 0.0f;
  }
  for (const int count : outside) {
    if (count == 8) return true;
  }
  return false;
}

GpuModel::GpuModel(const ModelData& model, const std::vector<std::string>& animated_nodes)
    : materials_(model.materials) {
  // Which animated slot each node belongs to (-1: static), and its transform relative to
  // that slot's frame (or to the model when static). Parents precede children.
  const size_t n = model.nodes.size();
  std::vector<int> slot(n, -1);
  std::vector<Lod> lod(n, Lod::kAlways);
  std::vector<Mat4f> relative(n, Mat4f::Identity());
  std::vector<Mat4f> global(n, Mat4f::Identity());
  animated_base_.assign(animated_nodes.size(), Mat4f::Identity());
  for (size_t i = 0; i < n; ++i) {
    const NodeData& node = model.nodes[i];
    const int parent = node.parent;
    global[i] = parent < 0 ? node.local : global[static_cast<size_t>(parent)] * node.local;
    slot[i] = parent < 0 ? -1 : slot[static_cast<size_t>(parent)];
    lod[i] = LodOfNodeName(node.name);
    if (lod[i] == Lod::kAlways && parent >= 0) lod[i] = lod[static_cast<size_t>(parent)];
    relative[i] = parent < 0 ? node.local : relative[static_cast<size_t>(parent)] * node.local;
    for (size_t a = 0; a < animated_nodes.size(); ++a) {
      if (node.name == animated_nodes[a]) {
        slot[i] = static_cast<int>(a);
        relative[i] = Mat4f::Identity();
        animated_base_[a] = global[i];
      }
    }
  }
  for (const std::string& name : animated_nodes) {
    if (model.FindNode(name) < 0) {
      throw Error("asset '" + model.source + "' has no node named '" + name + "'");
    }
  }

  // (slot, material, cell, level of detail) -> geometry. Static nodes are grouped by the
  // ground cell their origin is in, so that batches outside the view can be culled; the
  // helicopter's nodes all fall in one cell.
  std::map<std::tuple<int, unsigned, int, int, Lod>, CpuBatch> cpu;
  for (size_t i = 0; i < n; ++i) {
    const Vec3f origin = relative[i].block<3, 1>(0, 3);
    const int cell_x = slot[i] < 0 ? static_cast<int>(std::floor(origin.x() / kCell_m)) : 0;
    const int cell_z = slot[i] < 0 ? static_cast<int>(std::floor(origin.z() / kCell_m)) : 0;
    for (const unsigned m : model.nodes[i].meshes) {
      const MeshData& mesh = model.meshes[m];
      Append(mesh, relative[i], &cpu[{slot[i], mesh.material, cell_x, cell_z, lod[i]}]);
    }
  }
  for (const MaterialData& material : materials_) features_.push_back(SceneFeatures(material));

  for (const auto& [key, geometry] : cpu) {
    if (geometry.indices.empty()) continue;
    Batch batch;
    batch.animated_slot = std::get<0>(key);
    batch.material = std::get<1>(key);
    batch.lod = std::get<4>(key);
    batch.box_min = Vec3f::Constant(std::numeric_limits<float>::infinity());
    batch.box_max = -batch.box_min;
    for (size_t v = 0; v + 5 < geometry.vertices.size(); v += 6) {
      const Vec3f p(geometry.vertices[v], geometry.vertices[v + 1], geometry.vertices[v + 2]);
      batch.box_min = batch.box_min.cwiseMin(p);
      batch.box_max = batch.box_max.cwiseMax(p);
    }
    batch.index_count = static_cast<GLsizei>(geometry.indices.size());
    glBindVertexArray(batch.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, batch.vertices.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(geometry.vertices.size() * sizeof(float)),
                 geometry.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, batch.indices.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(geometry.indices.size() * sizeof(unsigned)),
                 geometry.indices.data(), GL_STATIC_DRAW);
    constexpr GLsizei kStride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    batches_.push_back(std::move(batch));
  }
}

std::set<unsigned> GpuModel::scene_variants() const {
  std::set<unsigned> variants;
  for (const Batch& batch : batches_) variants.insert(features_[batch.material]);
  return variants;
}

size_t GpuModel::Draw(const ProgramFor& program_for, const Mat4f& model_to_world,
                      const std::vector<Mat4f>& animated, DrawPass pass,
                      const DrawView* view) const {
  size_t triangles = 0;
  for (const Batch& batch : batches_) {
    const MaterialData& material = materials_[batch.material];
    if (material.translucent() != (pass == DrawPass::kTranslucent)) continue;
    const bool cockpit = material.name.rfind("cockpit_", 0) == 0;
    if (pass == DrawPass::kOpaque && cockpit) continue;
    if (pass == DrawPass::kInterior && batch.animated_slot < 0 && !cockpit) continue;
    Mat4f model = model_to_world;
    if (batch.animated_slot >= 0) {
      const auto s = static_cast<size_t>(batch.animated_slot);
      model = model * animated_base_[s] * (s < animated.size() ? animated[s] : Mat4f::Identity());
    }
    if (view != nullptr ? !Drawn(model, batch, *view) : batch.lod == Lod::kFar) continue;
    const ShaderProgram& program = program_for(features_[batch.material]);
    program.Set("u_model", model);
    program.Set("u_color", material.color_linear);
    program.Set("u_alpha", material.alpha);
    program.Set("u_emissive", material.emissive);
    program.Set("u_roughness", material.roughness);
    glBindVertexArray(batch.vao.get());
    glDrawElements(GL_TRIANGLES, batch.index_count, GL_UNSIGNED_INT, nullptr);
    triangles += static_cast<size_t>(batch.index_count) / 3;
  }
  glBindVertexArray(0);
  return triangles;
}

}  // namespace vtol::render
