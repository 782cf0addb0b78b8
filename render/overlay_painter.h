// OverlayPainter: batches 2D shapes and text in pixel coordinates (y down) and draws them
// over the frame in one call. Colours are sRGB with straight alpha.
#pragma once

#include <string_view>
#include <vector>

#include "render/font.h"
#include "render/gl_objects.h"
#include "render/math.h"
#include "render/shader_program.h"

namespace vtol::render {

struct Rgba {
  float r, g, b, a;
};

class OverlayPainter {
 public:
  explicit OverlayPainter(const Font& font);  // uploads the font atlas

  void Begin(int width_px, int height_px);
  void Rect(float x0, float y0, float x1, float y1, const Rgba& color);
  // A polyline of the given width (pixels), as one quad per segment.
  void Polyline(const std::vector<Vec2f>& points, float width_px, const Rgba& color);
  // Text with its baseline at (x, y); returns the x where it ends.
  float Text(float x, float y, std::string_view text, const Rgba& color);
  // Draws what was batched since Begin (blending on, depth off) and clears the batch.
  void Flush();

  const Font& font() const { return font_; }

 private:
  void Vertex(float x, float y, float u, float v, const Rgba& c);
  void Quad(const Vec2f& a, const Vec2f& b, const Vec2f& c, const Vec2f& d, const Rgba& color);

  const Font& font_;
  ShaderProgram program_;
  GlTexture atlas_;
  GlVertexArray vao_;
  GlBuffer vbo_;
  std::vector<float> vertices_;  // x, y, u, v, r, g, b, a
  std::vector<GlyphQuad> glyphs_;
  int width_px_ = 1;
  int height_px_ = 1;
};

}  // namespace vtol::render
