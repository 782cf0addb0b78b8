#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <array>
#include <utility>

#include "render/error.h"
#include "render/gl.h"

namespace vtol::render {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesa needs a colour buffer to make a context current; we draw into FBOs, so a
  // single pixel suffices.
  std::vector<unsigned char> dummy_buffer = std::vector<unsigned char>(4, 0);
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  // Newest first: the first version Mesa accepts is the highest it offers.
  constexpr std::array<std::pair<int, int>, 9> kVersions = {
      {{4, 6}, {4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}, {4, 0}, {3, 3}, {3, 2}}};
  for (const auto& [major, minor] : kVersions) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           minor,
                           0};
    impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (impl_->context != nullptr) {
      major_ = major;
      minor_ = minor;
      break;
    }
  }
  if (impl_->context == nullptr || major_ * 10 + minor_ < 33) {
    throw Error("cannot create an OSMesa OpenGL core-profile context (need >= 3.3)");
  }
  if (!OSMesaMakeCurrent(impl_->context, impl_->dummy_buffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(impl_->context);
    throw Error("cannot make the OSMesa context current");
  }
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  // Reversed Z with a float depth buffer (see render_target.cpp) needs depth in [0, 1];
  // glClipControl is core in 4.5 but libOSMesa does not export it, hence the lookup.
  using ClipControlFn = void (*)(GLenum, GLenum);
  auto clip_control = reinterpret_cast<ClipControlFn>(OSMesaGetProcAddress("glClipControl"));
  if (clip_control == nullptr) {
    OSMesaDestroyContext(impl_->context);
    throw Error("the OpenGL context lacks glClipControl (OpenGL 4.5 / ARB_clip_control)");
  }
  clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
}

GlContext::~GlContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

}  // namespace vtol::render
