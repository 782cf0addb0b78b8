#include "render/ground_textures.h"

#include <cmath>

#include "render/gl.h"

namespace vtol::render {
namespace {

constexpr int kNoiseSize = 256;
constexpr int kFieldSize = 128;

// A 32-bit integer hash (lowbias32) of a lattice point, wrapped to the tile period.
uint32_t HashPoint(int x, int y, int period) {
  uint32_t h = static_cast<uint32_t>((x % period + period) % period) * 0x9E3779B1u ^
               static_cast<uint32_t>((y % period + period) % period) * 0x85EBCA77u;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}

float Lattice(int x, int y, int period) {
  return static_cast<float>(HashPoint(x, y, period) >> 8) / 16777216.0f;
}

// Smoothly interpolated lattice noise with features `cell` texels wide, tiling at `size`.
float ValueNoise(int x, int y, int cell, int size) {
  const int period = size / cell;
  const int ix = x / cell, iy = y / cell;
  const float fx = static_cast<float>(x % cell) / static_cast<float>(cell);
  const float fy = static_cast<float>(y % cell) / static_cast<float>(cell);
  const float u = fx * fx * (3.0f - 2.0f * fx), v = fy * fy * (3.0f - 2.0f * fy);
  const float a = Lattice(ix, iy, period), b = Lattice(ix + 1, iy, period);
  const float c = Lattice(ix, iy + 1, period), d = Lattice(ix + 1, iy + 1, period);
  return (a + (b - a) * u) * (1.0f - v) + (c + (d - c) * u) * v;
}

uint8_t ToByte(float v) {
  return static_cast<uint8_t>(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f));
}

void Upload(GLuint texture, GLenum format, GLenum internal_format, int size,
            const std::vector<uint8_t>& pixels, GLenum min_filter, GLenum mag_filter) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), size, size, 0, format,
               GL_UNSIGNED_BYTE, pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag_filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace

std::vector<uint8_t> MakeNoiseImage(int size_px) {
  std::vector<uint8_t> r(static_cast<size_t>(size_px) * static_cast<size_t>(size_px));
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      const float fine = 0.5f * ValueNoise(x, y, 4, size_px) + 0.3f * ValueNoise(x, y, 2, size_px) +
                         0.2f * ValueNoise(x, y, 32, size_px);
      r[static_cast<size_t>(y) * static_cast<size_t>(size_px) + static_cast<size_t>(x)] =
          ToByte(fine);
    }
  }
  return r;
}

std::vector<uint8_t> MakeFieldImage(int size_px) {
  std::vector<uint8_t> rg(static_cast<size_t>(size_px) * static_cast<size_t>(size_px) * 2);
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      const uint32_t h = HashPoint(x + 17, y + 3, size_px);
      const size_t i =
          (static_cast<size_t>(y) * static_cast<size_t>(size_px) + static_cast<size_t>(x)) * 2;
      rg[i] = static_cast<uint8_t>(h >> 24);
      rg[i + 1] = static_cast<uint8_t>(h >> 16);
    }
  }
  return rg;
}

GroundTextures::GroundTextures() {
  // Bilinear within the nearest mip level: trilinear doubles llvmpipe's cost per fetch
  // for a difference hidden by the haze.
  Upload(noise_.get(), GL_RED, GL_R8, kNoiseSize, MakeNoiseImage(kNoiseSize),
         GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
  Upload(fields_.get(), GL_RG, GL_RG8, kFieldSize, MakeFieldImage(kFieldSize),
         GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
}

void GroundTextures::Bind(int noise_unit, int fields_unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + noise_unit));
  glBindTexture(GL_TEXTURE_2D, noise_.get());
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + fields_unit));
  glBindTexture(GL_TEXTURE_2D, fields_.get());
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace vtol::render
