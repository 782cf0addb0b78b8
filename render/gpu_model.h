// GpuModel: a ModelData uploaded to GL for drawing. Static geometry is baked into model
// space and merged into one batch per material, square cell of the ground and level of
// detail (the airfield's ~2000 tree instances become a few dozen draw calls, the cells
// outside the view are skipped, and distant trees drawn with fewer triangles); each named
// animated node keeps its own batches, drawn with an extra transform supplied per frame
// (the rotors' spin).
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "render/asset_model.h"
#include "render/gl_objects.h"
#include "render/math.h"
#include "render/shader_program.h"

namespace vtol::render {

// Levels of detail: a node whose name ends in "@near", and everything below it, is drawn
// only where a metre at its batch's nearest point spans at least kFarLodBelowPxPerM
// pixels; one whose name ends in "@far" only where it spans fewer. The airfield's distant
// trees are a few pixels tall, and their full meshes cost llvmpipe the setup of many
// triangles smaller than a pixel. Without a DrawView, "@near" is drawn.
enum class Lod { kAlways, kNear, kFar };
inline constexpr float kFarLodBelowPxPerM = 0.5f;  // a 10 m tree then stands 5 pixels tall
Lod LodOfNodeName(const std::string& name);
// Whether batches of `lod` are drawn where a metre spans px_per_m pixels.
bool LodDrawn(Lod lod, float px_per_m);

// What Draw needs to know of the view to leave batches out: the frustum, and for the
// levels of detail the eye and the pixels a metre spans one metre in front of it
// (projection(1, 1) * height_px / 2).
struct DrawView {
  Mat4f view_projection = Mat4f::Identity();
  Vec3f eye_m = Vec3f::Zero();
  float px_per_m_at_1m = 1.0f;
};

// kOpaque: the opaque batches a viewer outside sees, all but the cockpit's (materials
// named "cockpit_*", hidden inside the hull). kInterior: for a viewer inside the model,
// the opaque batches of the cockpit and of animated nodes only (the cockpit camera sees
// the panel, the window frames and the rotors, not the hull around it).
enum class DrawPass { kOpaque, kTranslucent, kInterior };

class GpuModel {
 public:
  // Throws Error if a name in animated_nodes is not a node of the model.
  GpuModel(const ModelData& model, const std::vector<std::string>& animated_nodes);

  // The program for a batch, given its material's SceneFeatures, put in use.
  using ProgramFor = std::function<const ShaderProgram&(unsigned scene_features)>;

  // Draws the batches of `pass`, each with the program `program_for` puts in use.
  // model_to_world places the model; animated[i] is applied in the frame of
  // animated_nodes[i] (identity: at rest). Sets u_model and the material uniforms
  // u_color, u_alpha, u_emissive, u_roughness.
  // With a view given, batches whose bounding box lies wholly outside the view frustum
  // are skipped (culled on the CPU: llvmpipe's vertex work runs on one thread), and each
  // level of detail is drawn where LodDrawn says. Returns the triangles drawn.
  size_t Draw(const ProgramFor& program_for, const Mat4f& model_to_world,
              const std::vector<Mat4f>& animated, DrawPass pass,
              const DrawView* view = nullptr) const;

  // The SceneFeatures of the materials the batches use: the scene variants to compile.
  std::set<unsigned> scene_variants() const;

 private:
  struct Batch {
    GlVertexArray vao;
    GlBuffer vertices;
    GlBuffer indices;
    GLsizei index_count = 0;
    unsigned material = 0;
    int animated_slot = -1;  // -1: static
    Lod lod = Lod::kAlways;
    Vec3f box_min = Vec3f::Zero(), box_max = Vec3f::Zero();  // model (or slot) space
  };
  static bool OutsideFrustum(const Mat4f& clip_from_model, const Batch& batch);
  static bool Drawn(const Mat4f& model_to_world, const Batch& batch, const DrawView& view);

  std::vector<Batch> batches_;
  std::vector<MaterialData> materials_;
  std::vector<unsigned> features_;    // per material: its SceneFeatures
  std::vector<Mat4f> animated_base_;  // model-space frame of each animated node
};

}  // namespace vtol::render
