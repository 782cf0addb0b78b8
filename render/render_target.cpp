#include "render/render_target.h"

#include <cstring>
#include <string>

#include "render/error.h"

namespace vtol::render {
namespace {

void CheckComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(std::string("the ") + what + " framebuffer is incomplete (status 0x" +
                std::to_string(status) + ")");
  }
}

}  // namespace

RenderTarget::RenderTarget(int width_px, int height_px, int samples)
    : width_px_(width_px), height_px_(height_px), samples_(samples) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples < 1 || samples > max_samples) {
    throw Error("anti-aliasing samples must be 1.." + std::to_string(max_samples) + ", got " +
                std::to_string(samples));
  }
  // Float depth with reversed Z (see math.h) for uniform precision out to the horizon.
  // Mesa rounds a request for 1 sample up to its smallest multisample count (4 on
  // llvmpipe): 1 means single-sampled storage.
  const GLsizei storage_samples = samples > 1 ? samples : 0;
  glBindRenderbuffer(GL_RENDERBUFFER, draw_color_.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_RGBA8, width_px, height_px);
  glBindRenderbuffer(GL_RENDERBUFFER, draw_depth_.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_DEPTH_COMPONENT32F,
                                   width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            draw_color_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            draw_depth_.get());
  CheckComplete("drawing");

  glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            resolve_color_.get());
  CheckComplete("resolve");
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void RenderTarget::BindForDrawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
  glViewport(0, 0, width_px_, height_px_);
}

void RenderTarget::ResolveInto(Image* out) {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
    glBlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());  // nothing to resolve
  }
  const size_t row_bytes = static_cast<size_t>(width_px_) * 4;
  bottom_up_.resize(row_bytes * static_cast<size_t>(height_px_));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL's rows run bottom to top; images and video run top to bottom.
  out->width_px = width_px_;
  out->height_px = height_px_;
  out->rgba.resize(bottom_up_.size());
  for (int y = 0; y < height_px_; ++y) {
    std::memcpy(&out->rgba[static_cast<size_t>(y) * row_bytes],
                &bottom_up_[static_cast<size_t>(height_px_ - 1 - y) * row_bytes], row_bytes);
  }
}

}  // namespace vtol::render
