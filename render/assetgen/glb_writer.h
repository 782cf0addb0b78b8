// Writes a generated model as binary glTF 2.0 (.glb), the format assimp loads with node
// names, hierarchy and material colours intact. Output is byte-for-byte deterministic.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "render/assetgen/mesh_builder.h"

namespace vtol::assetgen {

struct Node {
  std::string name;
  Vec3 translation = Vec3::Zero();
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
  Vec3 scale = Vec3::Ones();
  int mesh = -1;  // index into Model::meshes, or -1
  std::vector<Node> children;
};

struct NamedMesh {
  std::string name;
  MeshBuilder builder;
};

struct Model {
  std::vector<Material> materials;  // every material a mesh names must be listed
  std::vector<NamedMesh> meshes;
  Node root;
};

// Throws std::runtime_error when a mesh names an unknown material or the file can't be written.
void WriteGlb(const Model& model, const std::filesystem::path& path);

}  // namespace vtol::assetgen
