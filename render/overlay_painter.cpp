#include "render/overlay_painter.h"

#include "render/shaders.h"

namespace vtol::render {

OverlayPainter::OverlayPainter(const Font& font)
    : font_(font), program_("overlay", shaders::kOverlayVertex, shaders::kOverlayFragment) {
  glBindTexture(GL_TEXTURE_2D, atlas_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlas_size_px(), font.atlas_size_px(), 0, GL_RED,
               GL_UNSIGNED_BYTE, font.atlas().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);

  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  constexpr GLsizei kStride = 8 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(4 * sizeof(float)));
  glBindVertexArray(0);
}

void OverlayPainter::Begin(int width_px, int height_px) {
  width_px_ = width_px;
  height_px_ = height_px;
  vertices_.clear();
}

void OverlayPainter::Vertex(float x, float y, float u, float v, const Rgba& c) {
  vertices_.insert(vertices_.end(), {x, y, u, v, c.r, c.g, c.b, c.a});
}

void OverlayPainter::Quad(const Vec2f& a, const Vec2f& b, const Vec2f& c, const Vec2f& d,
                          const Rgba& color) {
  for (const Vec2f* p : {&a, &b, &c, &a, &c, &d}) Vertex(p->x(), p->y(), -1.0f, -1.0f, color);
}

void OverlayPainter::Rect(float x0, float y0, float x1, float y1, const Rgba& color) {
  Quad(Vec2f(x0, y0), Vec2f(x1, y0), Vec2f(x1, y1), Vec2f(x0, y1), color);
}

void OverlayPainter::Polyline(const std::vector<Vec2f>& points, float width_px, const Rgba& color) {
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec2f d = points[i] - points[i - 1];
    if (d.squaredNorm() < 1e-6f) continue;
    // Extend each segment by half the width so that joints overlap without gaps.
    const Vec2f along = d.normalized() * (0.5f * width_px);
    const Vec2f normal(-along.y(), along.x());
    const Vec2f p0 = points[i - 1] - along, p1 = points[i] + along;
    Quad(p0 + normal, p1 + normal, p1 - normal, p0 - normal, color);
  }
}

float OverlayPainter::Text(float x, float y, std::string_view text, const Rgba& color) {
  glyphs_.clear();
  const float end = font_.Layout(text, x, y, &glyphs_);
  for (const GlyphQuad& g : glyphs_) {
    Vertex(g.x0, g.y0, g.u0, g.v0, color);
    Vertex(g.x1, g.y0, g.u1, g.v0, color);
    Vertex(g.x1, g.y1, g.u1, g.v1, color);
    Vertex(g.x0, g.y0, g.u0, g.v0, color);
    Vertex(g.x1, g.y1, g.u1, g.v1, color);
    Vertex(g.x0, g.y1, g.u0, g.v1, color);
  }
  return end;
}

void OverlayPainter::Flush() {
  if (vertices_.empty()) return;
  program_.Use();
  program_.Set("u_viewport_px",
               Vec2f(static_cast<float>(width_px_), static_cast<float>(height_px_)));
  program_.Set("u_font", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_.get());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)),
               vertices_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size() / 8));
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
  vertices_.clear();
}

}  // namespace vtol::render
