// RenderTarget: the offscreen framebuffers one frame is drawn into. A multisampled colour
// (8-bit, holding sRGB-encoded values) + float depth pair takes the drawing; a
// single-sample buffer takes the resolve, and is read back into an Image.
#pragma once

#include "render/gl_objects.h"
#include "render/image.h"

namespace vtol::render {

class RenderTarget {
 public:
  // samples: 1 (no anti-aliasing) up to GL_MAX_SAMPLES. Throws Error if GL refuses.
  RenderTarget(int width_px, int height_px, int samples);

  void BindForDrawing() const;
  // Resolves the samples and reads the frame into *out (resized as needed).
  void ResolveInto(Image* out);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  int width_px_;
  int height_px_;
  GlFramebuffer draw_fbo_;
  GlRenderbuffer draw_color_;
  GlRenderbuffer draw_depth_;
  GlFramebuffer resolve_fbo_;
  GlRenderbuffer resolve_color_;
  std::vector<uint8_t> bottom_up_;  // glReadPixels order, reused across frames
  int samples_ = 1;
};

}  // namespace vtol::render
