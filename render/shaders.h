// GLSL sources of the renderer's programs (GLSL 3.30 core, which every context we accept
// compiles). All shading is in linear light, encoded to sRGB as each fragment is written.
#pragma once

namespace vtol::render::shaders {

// Lit geometry: sun + sky/ground ambient, a specular lobe and sky reflection by
// roughness, procedural detail on terrain and pavement, distance haze. Without a
// "#version" line: ScenePrograms prefixes it and the defines of each variant.
extern const char* const kSceneVertex;
extern const char* const kSceneFragment;

// Full-screen sky at infinite depth, drawn after the opaque geometry so that only the
// pixels left uncovered are shaded: a horizon-to-zenith gradient with a sun glow,
// matching the haze colour at the horizon so distant terrain fades into it.
extern const char* const kSkyVertex;
extern const char* const kSkyFragment;

// Planar projected shadow of the aircraft on the ground, its depth computed per pixel
// so that overlapping triangles darken a pixel once.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// 2D overlay in pixel coordinates: solid triangles and font-atlas glyphs, sRGB colours.
extern const char* const kOverlayVertex;
extern const char* const kOverlayFragment;

}  // namespace vtol::render::shaders
