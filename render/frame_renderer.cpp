#include "render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "base/data_dir.h"
#include "render/asset_model.h"
#include "render/edge_smoothing.h"
#include "render/error.h"
#include "render/font.h"
#include "render/ghost_legend.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"
#include "render/gpu_model.h"
#include "render/ground_textures.h"
#include "render/overlay.h"
#include "render/overlay_painter.h"
#include "render/render_target.h"
#include "render/scene_programs.h"
#include "render/shader_program.h"
#include "render/shaders.h"
#include "render/windsock.h"

namespace vtol::render {
namespace {

// A clear, slightly hazy mid-morning: the sun high behind the chase and side cameras
// (to starboard and aft of the aircraft), so the side the viewer sees is lit.
struct Lighting {
  Vec3f sun_dir = Vec3f(-0.35f, 0.75f, 0.55f).normalized();  // towards the sun
  Vec3f sun_color = Vec3f(2.05f, 1.95f, 1.8f);
  Vec3f sky_ambient = Vec3f(0.33f, 0.40f, 0.52f);
  Vec3f ground_ambient = Vec3f(0.12f, 0.12f, 0.09f);
  Vec3f zenith_color = Vec3f(0.10f, 0.22f, 0.58f);
  Vec3f haze_color = Vec3f(0.52f, 0.60f, 0.72f);
  float haze_density_per_m = 1.0e-4f;  // ~30 km visibility
};

constexpr float kShadowPlaneY_m = 0.08f;  // just above the runway paint
const std::vector<std::string> kRotorNodes = {"rotor_fwd", "rotor_aft"};

// Projects world points along the sun direction onto the plane y = plane_y.
Mat4f ShadowMatrix(const Vec3f& sun_dir, float plane_y) {
  Mat4f m = Mat4f::Identity();
  const float kx = sun_dir.x() / sun_dir.y(), kz = sun_dir.z() / sun_dir.y();
  m(0, 1) = -kx;
  m(0, 3) = kx * plane_y;
  m(1, 1) = 0.0f;
  m(1, 3) = plane_y;
  m(2, 1) = -kz;
  m(2, 3) = kz * plane_y;
  return m;
}

// The part of the screen (normalized device coordinates) where the sky can show: the
// screen square clipped to the half-plane above a line a little below the horizon. The
// world direction through NDC (x, y) is forward + x right_scaled + y up_scaled, so its
// height dir.y is linear in x and y; a pixel is kept where dir.y > -margin |dir|, made
// conservative with the largest |dir| on the screen. The terrain (a 60 km square, its
// edge >= 26 km from the approach) covers everything below that line, so the sky,
// shaded per pixel at infinite depth, need not be rasterized over the ground.
std::vector<Vec2f> SkyPolygon(const Vec3f& forward, const Vec3f& right_scaled,
                              const Vec3f& up_scaled, float eye_height_m) {
  const float margin = std::max(eye_height_m, 0.0f) / 20000.0f + 0.01f;
  const float max_length =
      std::sqrt(forward.squaredNorm() + right_scaled.squaredNorm() + up_scaled.squaredNorm());
  const auto height = [&](const Vec2f& p) {
    return forward.y() + p.x() * right_scaled.y() + p.y() * up_scaled.y() + margin * max_length;
  };
  const std::vector<Vec2f> square = {Vec2f(-1, -1), Vec2f(1, -1), Vec2f(1, 1), Vec2f(-1, 1)};
  std::vector<Vec2f> kept;
  for (size_t i = 0; i < square.size(); ++i) {
    const Vec2f& a = square[i];
    const Vec2f& b = square[(i + 1) % square.size()];
    const float ha = height(a), hb = height(b);
    if (ha >= 0.0f) kept.push_back(a);
    if ((ha >= 0.0f) != (hb >= 0.0f)) kept.push_back(a + (b - a) * (ha / (ha - hb)));
  }
  return kept;  // 0 (looking at the ground only), 3, 4 or 5 corners
}

std::set<unsigned> SceneVariants(const GpuModel& a, const GpuModel& b) {
  std::set<unsigned> variants = a.scene_variants();
  variants.merge(b.scene_variants());
  return variants;
}

ModelData LoadAsset(const std::filesystem::path& dir, const char* name) {
  return LoadAssetModel(dir / name);
}

}  // namespace

std::filesystem::path DefaultAssetDir() {
  return base::ShippedDataDir() / "assets";
}
std::filesystem::path DefaultFontFile() {
  return VTOL_DEFAULT_FONT_FILE;
}

struct FrameRenderer::Impl {
  explicit Impl(const RendererConfig& c)
      : config(c),
        helicopter_data(LoadAsset(c.asset_dir, "helicopter.glb")),
        airfield_data(LoadAsset(c.asset_dir, "airfield.glb")),
        windsock(airfield_data),
        font(c.font_file, OverlayTextPx(c.height_px)),
        sky_program("sky", shaders::kSkyVertex, shaders::kSkyFragment),
        shadow_program("shadow", shaders::kShadowVertex, shaders::kShadowFragment),
        helicopter(helicopter_data, kRotorNodes),
        airfield(airfield_data, WindsockRig::MovingNodes()),
        scene_programs(SceneVariants(helicopter, airfield)),
        target(c.width_px, c.height_px, c.samples),
        painter(font) {}

  RendererConfig config;
  // CPU-side loads come first: a missing asset fails before any GL work.
  ModelData helicopter_data;
  ModelData airfield_data;
  WindsockRig windsock;
  Font font;
  GlContext context;  // must outlive every GL object below (declared after it)
  ShaderProgram sky_program;
  ShaderProgram shadow_program;
  GpuModel helicopter;
  GpuModel airfield;
  ScenePrograms scene_programs;
  RenderTarget target;
  OverlayPainter painter;
  GroundTextures ground_textures;
  std::vector<SkipRect> overlay_rects;  // left alone by the edge smoothing
  std::vector<float> luma_scratch;
  std::vector<uint8_t> copy_scratch;
  GlVertexArray empty_vao;  // the sky triangle needs a bound VAO but no attributes
  Lighting lighting;
};

FrameRenderer::FrameRenderer(const RendererConfig& config) {
  if (config.width_px < 16 || config.height_px < 16 || config.width_px > 8192 ||
      config.height_px > 8192) {
    throw Error("frame size must be 16..8192 pixels each way, got " +
                std::to_string(config.width_px) + "x" + std::to_string(config.height_px));
  }
  impl_ = std::make_unique<Impl>(config);
}

FrameRenderer::~FrameRenderer() = default;

const RendererConfig& FrameRenderer::config() const {
  return impl_->config;
}

std::string FrameRenderer::gl_description() const {
  return "OpenGL " + std::to_string(impl_->context.major_version()) + "." +
         std::to_string(impl_->context.minor_version()) + " core, " + impl_->context.renderer();
}

void FrameRenderer::Render(const FlightSample& sample, CameraKind camera_kind,
                           const StripChart* chart, Image* out, const Ghost* ghost) {
  const float aspect =
      static_cast<float>(impl_->config.width_px) / static_cast<float>(impl_->config.height_px);
  Render(sample, MakeCamera(camera_kind, PoseFromSample(sample), aspect), CameraName(camera_kind),
         chart, out, ghost);
}

void FrameRenderer::Render(const FlightSample& sample, const Camera& camera,
                           const std::string& camera_name, const StripChart* chart, Image* out,
                           const Ghost* ghost) {
  Impl& r = *impl_;
  const Lighting& light = r.lighting;
  const int w = r.config.width_px, h = r.config.height_px;
  const AircraftPose pose = PoseFromSample(sample);
  const Mat4f view_projection = camera.ViewProjection();
  const Mat4f aircraft_to_world = pose.ModelToWorld();
  // Tandem rotors turn in opposite directions: forward counter-clockwise seen from above
  // (positive about +Y), aft clockwise.
  const auto rotors_at = [&](double t_s) {
    const auto rotor_rad = static_cast<float>(std::fmod(t_s * r.config.rotor_rev_per_s, 1.0) * 2.0 *
                                              static_cast<double>(kPi));
    return std::vector<Mat4f>{Rotation(Vec3f::UnitY(), rotor_rad),
                              Rotation(Vec3f::UnitY(), -rotor_rad)};
  };
  const std::vector<Mat4f> rotors = rotors_at(sample.t_s);

  r.target.BindForDrawing();
  glClearDepth(0.0);             // reversed Z: 0 is infinitely far
  glClear(GL_DEPTH_BUFFER_BIT);  // no colour clear: the sky covers what geometry leaves
  const auto set_sky = [&](const ShaderProgram& p) {
    p.Set("u_sun_dir", light.sun_dir);
    p.Set("u_sun_color", light.sun_color);
    p.Set("u_zenith_color", light.zenith_color);
    p.Set("u_haze_color", light.haze_color);
  };

  // Opaque geometry: the helicopter, then the airfield.
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  r.ground_textures.Bind(1, 2);
  r.scene_programs.BeginFrame([&](const ShaderProgram& p) {
    set_sky(p);
    p.Set("u_view_projection", view_projection);
    p.Set("u_eye", camera.eye_m);
    p.Set("u_sky_ambient", light.sky_ambient);
    p.Set("u_ground_ambient", light.ground_ambient);
    p.Set("u_haze_density", light.haze_density_per_m);
    p.Set("u_noise", 1);
    p.Set("u_fields", 2);
    p.Set("u_alpha_scale", 1.0f);
  });
  const GpuModel::ProgramFor scene = [&](unsigned features) -> const ShaderProgram& {
    return r.scene_programs.Use(features);
  };
  // The helicopter first: the ground behind it then fails the depth test before shading.
  if (camera.inside_aircraft) {
    // From the pilot's seat: the panel, window frames and rotors, not the hull around.
    r.helicopter.Draw(scene, aircraft_to_world, rotors, DrawPass::kInterior);
  } else {
    r.helicopter.Draw(scene, aircraft_to_world, rotors, DrawPass::kOpaque);
  }
  // The windsock, part of the airfield, hangs in the steady wind the log gives for it.
  const DrawView view{view_projection, camera.eye_m,
                      camera.projection(1, 1) * 0.5f * static_cast<float>(h)};
  r.airfield.Draw(scene, Mat4f::Identity(),
                  r.windsock.NodeTransforms(WindsockShapeIn(sample.windsock_wx_mps)),
                  DrawPass::kOpaque, &view);

  // Sky where nothing opaque was drawn: its depth, 0, equals only the cleared value.
  glDepthFunc(GL_EQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  // The world direction through each pixel, for the sky and the shadow: rows of the view
  // matrix are the camera's right, up and backward axes.
  const Vec3f forward = -camera.view.block<1, 3>(2, 0).transpose();
  const Vec3f right_scaled = camera.view.block<1, 3>(0, 0).transpose() / camera.projection(0, 0);
  const Vec3f up_scaled = camera.view.block<1, 3>(1, 0).transpose() / camera.projection(1, 1);
  const auto set_view_rays = [&](const ShaderProgram& p) {
    p.Set("u_forward", forward);
    p.Set("u_right_scaled", right_scaled);
    p.Set("u_up_scaled", up_scaled);
  };
  r.sky_program.Use();
  set_sky(r.sky_program);
  set_view_rays(r.sky_program);
  const std::vector<Vec2f> sky = SkyPolygon(forward, right_scaled, up_scaled, camera.eye_m.y());
  if (sky.size() >= 3) {
    static const char* const kCorners[5] = {"u_corner0", "u_corner1", "u_corner2", "u_corner3",
                                            "u_corner4"};
    for (size_t i = 0; i < 5; ++i) r.sky_program.Set(kCorners[i], sky[std::min(i, sky.size() - 1)]);
    glBindVertexArray(r.empty_vao.get());
    glDrawArrays(GL_TRIANGLE_FAN, 0, static_cast<GLsizei>(sky.size()));
    glBindVertexArray(0);
  }
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);

  // The helicopter's shadow, flattened onto the ground along the sun. Depth writes stay
  // on and the test strict, and every shadow fragment of a pixel has the same depth
  // (shaders.cpp), so overlapping shadow triangles darken a pixel once only.
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  r.shadow_program.Use();
  r.shadow_program.Set("u_view_projection", view_projection);
  r.shadow_program.Set("u_shadow", ShadowMatrix(light.sun_dir, kShadowPlaneY_m));
  r.shadow_program.Set("u_viewport_px", Vec2f(static_cast<float>(w), static_cast<float>(h)));
  set_view_rays(r.shadow_program);
  r.shadow_program.Set("u_eye", camera.eye_m);
  r.shadow_program.Set("u_plane_y", kShadowPlaneY_m);
  r.shadow_program.Set("u_near", camera.projection(2, 3));
  r.shadow_program.Set("u_haze_density", light.haze_density_per_m);
  r.shadow_program.Set("u_shadow_alpha", 0.55f);
  r.helicopter.Draw([&](unsigned) -> const ShaderProgram& { return r.shadow_program; },
                    aircraft_to_world, rotors, DrawPass::kOpaque);

  // Translucent rotor discs last, without depth writes.
  glEnable(GL_CULL_FACE);
  glDepthMask(GL_FALSE);
  r.helicopter.Draw(scene, aircraft_to_world, rotors, DrawPass::kTranslucent);

  // The ghost last, over the finished scene. A depth-only pass first keeps, in each pixel,
  // its nearest surface alone, which the colour pass then blends (equal depth, no depth
  // writes): drawn in one pass, its hull's far side and cabin would show through its near
  // side, darker wherever more layers overlap. Its rotor discs and shadow are left out.
  if (ghost != nullptr) {
    const Mat4f ghost_to_world = PoseFromSample(ghost->sample).ModelToWorld();
    const std::vector<Mat4f> ghost_rotors = rotors_at(ghost->sample.t_s);
    glDisable(GL_BLEND);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_TRUE);
    r.helicopter.Draw(scene, ghost_to_world, ghost_rotors, DrawPass::kOpaque);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_EQUAL);
    glEnable(GL_BLEND);
    const GpuModel::ProgramFor ghost_scene = [&](unsigned features) -> const ShaderProgram& {
      const ShaderProgram& p = r.scene_programs.Use(features);
      p.Set("u_alpha_scale", kGhostAlpha);  // back to 1 when the next frame begins
      return p;
    };
    r.helicopter.Draw(ghost_scene, ghost_to_world, ghost_rotors, DrawPass::kOpaque);
    glDepthFunc(GL_GREATER);
  }
  r.scene_programs.EndFrame();
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  r.overlay_rects.clear();
  if (r.config.overlay) {
    r.painter.Begin(w, h);
    DrawOverlay(&r.painter, sample, chart, camera_name, w, h, &r.overlay_rects);
    if (ghost != nullptr) {
      DrawGhostLegend(&r.painter, GhostLegendLines(sample, *ghost), w, &r.overlay_rects);
    }
    r.painter.Flush();
  }
  r.target.ResolveInto(out);
  if (r.config.samples == 1 && r.config.smooth_edges) {
    SmoothEdges(out, r.overlay_rects, &r.luma_scratch, &r.copy_scratch);
  }
}

}  // namespace vtol::render
