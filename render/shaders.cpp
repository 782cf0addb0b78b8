#include "render/shaders.h"

namespace vtol::render::shaders {

// Shared by the scene and sky programs: the sky radiance in a world direction, and the
// sRGB encoding of a linear colour (done here rather than by an sRGB framebuffer, which
// triples llvmpipe's cost per pixel written; see docs/RENDER.md).
#define VTOL_SKY_GLSL                                                   \
  "uniform vec3 u_sun_dir;\n"                                           \
  "uniform vec3 u_sun_color;\n"                                         \
  "uniform vec3 u_zenith_color;\n"                                      \
  "uniform vec3 u_haze_color;\n"                                        \
  "vec3 Sky(vec3 dir) {\n"                                              \
  "  float up = max(dir.y, 0.0);\n"                                     \
  "  vec3 sky = mix(u_haze_color, u_zenith_color, sqrt(up));\n"         \
  "  float sun = max(dot(dir, u_sun_dir), 0.0);\n"                      \
  "  float s2 = sun * sun, s4 = s2 * s2, s8 = s4 * s4;\n"               \
  "  float s64 = s8 * s8 * s8 * s8 * s8 * s8 * s8 * s8;\n"              \
  "  sky += u_sun_color * (0.25 * s8 + 2.0 * s64 * s64 * s64 * s64);\n" \
  "  return sky;\n"                                                     \
  "}\n"                                                                 \
  "vec3 EncodeSrgb(vec3 linear) {\n"                                    \
  "  vec3 c = clamp(linear, 0.0, 1.0);\n"                               \
  "  vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);\n"                \
  "  return 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3;\n"  \
  "}\n"

// The scene program is compiled per variant (render/scene_programs.h): the "#version"
// line and the feature defines come first, then these sources.
const char* const kSceneVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;  // rigid transforms only; scale is baked at load
  gl_Position = u_view_projection * world;
}
)";

const char* const kSceneFragment = VTOL_SKY_GLSL R"(
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_color;
uniform float u_alpha;
uniform float u_alpha_scale;  // 1, or kGhostAlpha for a compare video's ghost
uniform vec3 u_emissive;
uniform float u_roughness;
uniform vec3 u_eye;
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
uniform float u_haze_density;
out vec4 frag_color;

uniform sampler2D u_noise;   // fine value noise, tiling, mipmapped
uniform sampler2D u_fields;  // one texel per 250 m field: crop (R) and shade (G)

vec3 Terrain(vec3 base, vec2 p) {
  vec3 color = base;
  bool airfield = p.x > -1000.0 && p.x < 1800.0 && abs(p.y) < 260.0;
  if (!airfield) {
    // A patchwork of 250 m fields: pasture, hay, stubble, ploughed earth, crops.
    vec2 field = texture(u_fields, p / (250.0 * 128.0)).rg;
    float h = field.r;
    if (h < 0.30) color = base;
    else if (h < 0.50) color = base * vec3(1.35, 1.2, 0.75);
    else if (h < 0.65) color = vec3(0.19, 0.15, 0.06);
    else if (h < 0.78) color = vec3(0.08, 0.055, 0.03);
    else color = base * vec3(0.75, 1.05, 0.7);
    color *= 0.8 + 0.4 * field.g;
  }
  // One lookup only: each texture fetch costs llvmpipe as much as the rest of the shading.
  color *= 0.7 + 0.6 * texture(u_noise, p / 48.0).r;  // tufts and patches, ~1 m
  return color;
}

void main() {
#ifdef TERRAIN_DETAIL
  // The ground is flat (the airfield's "grass"): its normal needs no interpolation, and
  // the lighting below folds to constants over half the screen.
  vec3 n = vec3(0.0, 1.0, 0.0);
#else
  vec3 n = normalize(v_normal);
#endif
  vec3 to_eye = u_eye - v_world;
  float distance_m = length(to_eye);
  vec3 v = to_eye / distance_m;
#ifdef TWO_SIDED
  if (dot(n, v) < 0.0) n = -n;
#endif

  vec3 albedo = u_color;
#if defined(TERRAIN_DETAIL)
  albedo = Terrain(u_color, v_world.xz);
#elif defined(PAVEMENT_DETAIL)
  albedo *= 0.85 + 0.3 * texture(u_noise, v_world.xz / 20.0).r;
#endif
  float n_dot_l = max(dot(n, u_sun_dir), 0.0);
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.y);
  vec3 color = albedo * (ambient + u_sun_color * n_dot_l);
#ifdef GLOSSY
  // A Blinn-Phong highlight and a Fresnel-weighted sky reflection.
  float gloss = 1.0 - u_roughness;
  vec3 h = normalize(u_sun_dir + v);
  float shininess = mix(8.0, 400.0, gloss * gloss);
  color += u_sun_color * gloss * 0.5 * pow(max(dot(n, h), 0.0), shininess) * step(0.0, n_dot_l);
  float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  color += gloss * gloss * fresnel * Sky(reflect(-v, n)) * 0.6;
#endif

  float haze = 1.0 - exp(-distance_m * u_haze_density);
#ifdef EMISSIVE
  color += u_emissive * 3.0;
  // A lamp brighter than white keeps its hue: clipping each channel at 1 would turn the
  // green threshold lights cyan.
  color /= max(1.0, max(color.r, max(color.g, color.b)));
  haze *= 0.4;  // lamps shine through the haze
#endif
  color = mix(color, u_haze_color, haze);
  frag_color = vec4(EncodeSrgb(color), u_alpha * u_alpha_scale);
}
)";

const char* const kSkyVertex = R"(#version 330 core
// A fan of up to five corners in normalized device coordinates: the part of the screen
// above (and a little below) the horizon, where the terrain cannot reach.
uniform vec2 u_corner0, u_corner1, u_corner2, u_corner3, u_corner4;
out vec2 v_ndc;
void main() {
  vec2 corners[5] = vec2[5](u_corner0, u_corner1, u_corner2, u_corner3, u_corner4);
  vec2 p = corners[gl_VertexID];
  v_ndc = p;
  gl_Position = vec4(p, 0.0, 1.0);  // depth 0: infinitely far (reversed Z)
}
)";

const char* const kSkyFragment = "#version 330 core\n" VTOL_SKY_GLSL R"(
in vec2 v_ndc;
uniform vec3 u_forward;       // camera forward, world frame
uniform vec3 u_right_scaled;  // camera right * tan(fov_x / 2)
uniform vec3 u_up_scaled;     // camera up * tan(fov_y / 2)
out vec4 frag_color;
void main() {
  vec3 dir = normalize(u_forward + v_ndc.x * u_right_scaled + v_ndc.y * u_up_scaled);
  frag_color = vec4(EncodeSrgb(Sky(dir)), 1.0);
}
)";

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_shadow;  // projects world points along the sun onto the ground plane
uniform mat4 u_view_projection;
void main() {
  gl_Position = u_view_projection * (u_shadow * u_model * vec4(a_position, 1.0));
}
)";

// The shadow's triangles overlap. Each fragment's depth is that of the shadow plane seen
// through the pixel's centre, computed from the pixel alone, so every triangle covering a
// pixel gives it the same depth to the last bit: with the strict depth test and depth
// writes, the first darkens the pixel and the others fail. (Interpolated depths of
// coplanar triangles differ in the last bits, and left a speckle of doubly dark pixels.)
const char* const kShadowFragment = R"(#version 330 core
uniform vec2 u_viewport_px;
uniform vec3 u_forward;       // camera forward, world frame
uniform vec3 u_right_scaled;  // camera right * tan(fov_x / 2)
uniform vec3 u_up_scaled;     // camera up * tan(fov_y / 2)
uniform vec3 u_eye;
uniform float u_plane_y;  // the shadow plane's height
uniform float u_near;     // reversed Z: depth = near / distance along forward
uniform float u_haze_density;
uniform float u_shadow_alpha;
out vec4 frag_color;
void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport_px * 2.0 - 1.0;
  vec3 dir = u_forward + ndc.x * u_right_scaled + ndc.y * u_up_scaled;  // forward part 1
  float t = (u_plane_y - u_eye.y) / dir.y;
  if (!(t > 0.0)) discard;  // the plane is not below the eye through this pixel
  gl_FragDepth = u_near / t;
  float haze = 1.0 - exp(-t * length(dir) * u_haze_density);
  frag_color = vec4(0.0, 0.0, 0.0, u_shadow_alpha * (1.0 - haze));
}
)";

const char* const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec2 a_uv;  // atlas coordinates; negative: solid fill
layout(location = 2) in vec4 a_color_srgb;
uniform vec2 u_viewport_px;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color_srgb;  // the framebuffer holds sRGB-encoded values
  vec2 ndc = vec2(a_position_px.x / u_viewport_px.x * 2.0 - 1.0,
                  1.0 - a_position_px.y / u_viewport_px.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 frag_color;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texture(u_font, v_uv).r;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

#undef VTOL_SKY_GLSL

}  // namespace vtol::render::shaders
