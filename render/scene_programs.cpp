#include "render/scene_programs.h"

#include <string>

#include "render/error.h"
#include "render/shaders.h"

namespace vtol::render {

unsigned SceneFeatures(const MaterialData& material) {
  unsigned features = 0;
  // The shader adds procedural detail to these broad surfaces (fields, pavement texture),
  // the motion and distance cues a flat colour would lack.
  const std::string& name = material.name;
  if (name == "grass") features |= kTerrainDetail;
  if (name == "asphalt" || name == "shoulder" || name == "concrete" || name == "road") {
    features |= kPavementDetail;
  }
  if (1.0f - material.roughness > 0.25f) features |= kGlossy;
  if (material.emissive.squaredNorm() > 0.0f) features |= kEmissive;
  if (material.translucent()) features |= kTwoSided;
  return features;
}

namespace {

std::string Defines(unsigned features) {
  std::string defines;
  if (features & kTerrainDetail) defines += "#define TERRAIN_DETAIL\n";
  if (features & kPavementDetail) defines += "#define PAVEMENT_DETAIL\n";
  if (features & kGlossy) defines += "#define GLOSSY\n";
  if (features & kEmissive) defines += "#define EMISSIVE\n";
  if (features & kTwoSided) defines += "#define TWO_SIDED\n";
  return defines;
}

}  // namespace

ScenePrograms::ScenePrograms(const std::set<unsigned>& variants) {
  for (const unsigned features : variants) {
    const std::string prefix = std::string("#version 330 core\n") + Defines(features);
    variants_[features].program = std::make_unique<ShaderProgram>(
        "scene/" + std::to_string(features), prefix + shaders::kSceneVertex,
        prefix + shaders::kSceneFragment);
  }
}

void ScenePrograms::BeginFrame(std::function<void(const ShaderProgram&)> set_frame_uniforms) {
  set_frame_uniforms_ = std::move(set_frame_uniforms);
  ++frame_;
}

const ShaderProgram& ScenePrograms::Use(unsigned features) {
  if (!set_frame_uniforms_) throw Error("scene shader used outside BeginFrame/EndFrame");
  const auto found = variants_.find(features);
  if (found == variants_.end()) {
    throw Error("scene shader variant " + std::to_string(features) + " was not compiled");
  }
  Variant& variant = found->second;
  variant.program->Use();
  if (variant.frame_set != frame_) {
    set_frame_uniforms_(*variant.program);
    variant.frame_set = frame_;
  }
  return *variant.program;
}

}  // namespace vtol::render
