#include "render/assetgen/glb_writer.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace vtol::assetgen {
namespace {

using nlohmann::json;

constexpr uint32_t kArrayBuffer = 34962;         // bufferView target for vertex attributes
constexpr uint32_t kElementArrayBuffer = 34963;  // bufferView target for indices
constexpr uint32_t kFloat = 5126;                // accessor componentType
constexpr uint32_t kUnsignedInt = 5125;

// Shares identical (position, normal) vertices of a triangle soup: smooth lofts shrink
// about fourfold. Keys are the exact float bits, so the output stays deterministic.
struct Indexed {
  std::vector<float> positions, normals;
  std::vector<uint32_t> indices;
};

Indexed Deduplicate(const Primitive& soup) {
  Indexed out;
  std::map<std::array<uint32_t, 6>, uint32_t> seen;
  const size_t count = soup.positions.size() / 3;
  for (size_t i = 0; i < count; ++i) {
    std::array<uint32_t, 6> key;
    std::memcpy(key.data(), &soup.positions[3 * i], 12);
    std::memcpy(key.data() + 3, &soup.normals[3 * i], 12);
    const auto [it, inserted] = seen.emplace(key, static_cast<uint32_t>(out.positions.size() / 3));
    if (inserted) {
      out.positions.insert(out.positions.end(), &soup.positions[3 * i], &soup.positions[3 * i] + 3);
      out.normals.insert(out.normals.end(), &soup.normals[3 * i], &soup.normals[3 * i] + 3);
    }
    out.indices.push_back(it->second);
  }
  return out;
}

void AppendBytes(std::vector<uint8_t>* out, const void* data, size_t size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

void AppendU32(std::vector<uint8_t>* out, uint32_t value) {
  AppendBytes(out, &value, 4);
}

size_t NodeJson(const Node& node, json* nodes) {
  json j;
  j["name"] = node.name;
  if (!node.translation.isZero()) {
    j["translation"] = {node.translation.x(), node.translation.y(), node.translation.z()};
  }
  if (!node.rotation.isApprox(Eigen::Quaternionf::Identity())) {
    j["rotation"] = {node.rotation.x(), node.rotation.y(), node.rotation.z(), node.rotation.w()};
  }
  if (!node.scale.isOnes()) j["scale"] = {node.scale.x(), node.scale.y(), node.scale.z()};
  if (node.mesh >= 0) j["mesh"] = node.mesh;
  const size_t index = nodes->size();
  nodes->push_back(j);
  json children = json::array();
  for (const Node& child : node.children) {
    const size_t child_index = nodes->size();
    NodeJson(child, nodes);
    children.push_back(child_index);
  }
  if (!children.empty()) (*nodes)[index]["children"] = children;
  return index;
}

}  // namespace

void WriteGlb(const Model& model, const std::filesystem::path& path) {
  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "vtolsim make_assets"}};
  json materials = json::array();
  for (const Material& m : model.materials) {
    json pbr = {
        {"baseColorFactor", {m.color_linear.x(), m.color_linear.y(), m.color_linear.z(), m.alpha}},
        {"metallicFactor", 0.0},
        {"roughnessFactor", m.roughness}};
    json jm = {{"name", m.name}, {"pbrMetallicRoughness", pbr}};
    if (!m.emissive.isZero())
      jm["emissiveFactor"] = {m.emissive.x(), m.emissive.y(), m.emissive.z()};
    if (m.alpha < 1.0f) jm["alphaMode"] = "BLEND";
    materials.push_back(jm);
  }
  const auto material_index = [&](const std::string& name) {
    for (size_t i = 0; i < model.materials.size(); ++i) {
      if (model.materials[i].name == name) return i;
    }
    throw std::runtime_error("unknown material '" + name + "'");
  };

  std::vector<uint8_t> bin;
  json buffer_views = json::array();
  json accessors = json::array();
  json meshes = json::array();
  const auto add_view = [&](const auto& values, uint32_t target) {
    const size_t offset = bin.size();
    const size_t length = values.size() * sizeof(values[0]);
    AppendBytes(&bin, values.data(), length);
    buffer_views.push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
    return buffer_views.size() - 1;
  };
  for (const NamedMesh& mesh : model.meshes) {
    json primitives = json::array();
    for (const auto& [material, soup] : mesh.builder.primitives()) {
      const Indexed primitive = Deduplicate(soup);
      const size_t count = primitive.positions.size() / 3;
      Vec3 lo = Vec3::Constant(std::numeric_limits<float>::max());
      Vec3 hi = -lo;
      for (size_t i = 0; i < count; ++i) {
        const Vec3 p(primitive.positions[3 * i], primitive.positions[3 * i + 1],
                     primitive.positions[3 * i + 2]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      accessors.push_back({{"bufferView", add_view(primitive.positions, kArrayBuffer)},
                           {"componentType", kFloat},
                           {"count", count},
                           {"type", "VEC3"},
                           {"min", {lo.x(), lo.y(), lo.z()}},
                           {"max", {hi.x(), hi.y(), hi.z()}}});
      const size_t position_accessor = accessors.size() - 1;
      accessors.push_back({{"bufferView", add_view(primitive.normals, kArrayBuffer)},
                           {"componentType", kFloat},
                           {"count", count},
                           {"type", "VEC3"}});
      const size_t normal_accessor = accessors.size() - 1;
      accessors.push_back({{"bufferView", add_view(primitive.indices, kElementArrayBuffer)},
                           {"componentType", kUnsignedInt},
                           {"count", primitive.indices.size()},
                           {"type", "SCALAR"}});
      primitives.push_back(
          {{"attributes", {{"POSITION", position_accessor}, {"NORMAL", normal_accessor}}},
           {"indices", accessors.size() - 1},
           {"material", material_index(material)}});
    }
    meshes.push_back({{"name", mesh.name}, {"primitives", primitives}});
  }
  json nodes = json::array();
  NodeJson(model.root, &nodes);

  gltf["materials"] = materials;
  gltf["meshes"] = meshes;
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = buffer_views;
  gltf["buffers"] = json::array({{{"byteLength", bin.size()}}});
  gltf["nodes"] = nodes;
  gltf["scenes"] = json::array({{{"nodes", {0}}}});
  gltf["scene"] = 0;

  // GLB: 12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros.
  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::vector<uint8_t> file;
  AppendU32(&file, 0x46546C67);  // "glTF"
  AppendU32(&file, 2);
  AppendU32(&file, static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  AppendU32(&file, static_cast<uint32_t>(text.size()));
  AppendU32(&file, 0x4E4F534A);  // "JSON"
  AppendBytes(&file, text.data(), text.size());
  AppendU32(&file, static_cast<uint32_t>(bin.size()));
  AppendU32(&file, 0x004E4942);  // "BIN"
  AppendBytes(&file, bin.data(), bin.size());

  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace vtol::assetgen
