// Font: a TrueType font rasterised once (stb_truetype) into a coverage atlas, and laid out
// into textured quads in pixel coordinates. Covers ASCII, Latin-1 (°, ±) and Greek (θ, δ).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace vtol::render {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;  // atlas coordinates in [0, 1]
};

class Font {
 public:
  // Throws Error if the file is missing or not a font.
  Font(const std::filesystem::path& ttf_file, float pixel_height);

  // Appends the glyphs of UTF-8 `text` with the baseline starting at (x, y); returns the
  // pen's x after the last glyph.
  float Layout(std::string_view text, float x, float y, std::vector<GlyphQuad>* out) const;
  float Width(std::string_view text) const;

  float pixel_height() const { return pixel_height_; }
  float ascent_px() const { return ascent_px_; }
  int atlas_size_px() const { return atlas_size_px_; }
  const std::vector<uint8_t>& atlas() const { return atlas_; }  // one byte per texel

 private:
  struct Glyph {
    float x0, y0, x1, y1;  // atlas rectangle, texels
    float xoff, yoff, xoff2, yoff2;
    float xadvance;
  };
  const Glyph* Find(uint32_t codepoint) const;

  struct Range {
    uint32_t first;
    uint32_t count;
    size_t offset;  // into glyphs_
  };
  float pixel_height_;
  float ascent_px_ = 0.0f;
  int atlas_size_px_ = 0;
  std::vector<uint8_t> atlas_;
  std::vector<Range> ranges_;
  std::vector<Glyph> glyphs_;
};

}  // namespace vtol::render
