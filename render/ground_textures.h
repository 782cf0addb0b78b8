// GroundTextures: the two small textures that give the terrain and pavement their detail.
// Sampled with mipmaps, they band-limit themselves with distance (no shimmering), and a
// lookup costs llvmpipe far less than evaluating noise per pixel.
//   noise:  256x256 tileable value noise (2- to 32-texel features)
//   fields: 128x128, one texel per 250 m field; R picks the crop, G its shade
// Built from a fixed integer hash, so every run makes the same pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl_objects.h"

namespace vtol::render {

// The CPU images (exposed for tests): R8 noise and RG8 fields.
std::vector<uint8_t> MakeNoiseImage(int size_px);
std::vector<uint8_t> MakeFieldImage(int size_px);

class GroundTextures {
 public:
  GroundTextures();
  // Binds noise to texture unit `noise_unit` and fields to `fields_unit`.
  void Bind(int noise_unit, int fields_unit) const;

 private:
  GlTexture noise_;
  GlTexture fields_;
};

}  // namespace vtol::render
