// ScenePrograms: the scene shader compiled once for each combination of the features a
// material needs. llvmpipe runs both sides of every branch for each group of pixels, even
// a branch on a uniform that no pixel takes, so one shader with a branch per feature made
// every terrain pixel pay for the pavement texture lookup and the glossy highlight
// (measured: docs/RENDER.md). Each material is drawn with exactly the code it uses.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>

#include "render/asset_model.h"
#include "render/shader_program.h"

namespace vtol::render {

// Bits of a scene-shader variant.
enum SceneFeature : unsigned {
  kTerrainDetail = 1u << 0,   // the field patchwork and ~1 m tufts ("grass"; flat, facing up)
  kPavementDetail = 1u << 1,  // fine texture on asphalt, concrete, roads, shoulders
  kGlossy = 1u << 2,          // a sun highlight and sky reflection (roughness < 0.75)
  kEmissive = 1u << 3,        // self-lit lamps that shine through the haze
  kTwoSided = 1u << 4,        // translucent discs, lit from whichever side is seen
};

// The features a material needs: a pure function of its name and parameters.
unsigned SceneFeatures(const MaterialData& material);

class ScenePrograms {
 public:
  // Compiles one program per entry of `variants` (each a set of SceneFeature bits).
  // Needs a current GL context; throws Error if a variant does not compile.
  explicit ScenePrograms(const std::set<unsigned>& variants);

  // Starts a frame: `set_frame_uniforms` will be applied to each variant the first time
  // it is used in the frame (the camera, the lighting, the texture units). EndFrame drops
  // it (it may refer to the caller's locals).
  void BeginFrame(std::function<void(const ShaderProgram&)> set_frame_uniforms);
  void EndFrame() { set_frame_uniforms_ = nullptr; }

  // Puts the variant for `features` in use and returns it. Throws Error outside a frame
  // or for a variant not compiled at construction (bugs: the models' materials define
  // the set).
  const ShaderProgram& Use(unsigned features);

 private:
  struct Variant {
    std::unique_ptr<ShaderProgram> program;
    unsigned long frame_set = 0;  // the frame whose uniforms it holds
  };
  std::map<unsigned, Variant> variants_;
  std::function<void(const ShaderProgram&)> set_frame_uniforms_;
  unsigned long frame_ = 0;
};

}  // namespace vtol::render
