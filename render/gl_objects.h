// Move-only owners of GL object names (buffers, vertex arrays, textures, renderbuffers,
// framebuffers). Each deletes its name on destruction; the GlContext must still be current.
#pragma once

#include <utility>

#include "render/gl.h"

namespace vtol::render {

// Create and Delete make and free `n` names, as glGenBuffers and glDeleteBuffers do.
template <void (*Create)(GLsizei, GLuint*), void (*Delete)(GLsizei, const GLuint*)>
class GlName {
 public:
  GlName() { Create(1, &name_); }
  ~GlName() {
    if (name_ != 0) Delete(1, &name_);
  }
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      if (name_ != 0) Delete(1, &name_);
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint get() const { return name_; }

 private:
  GLuint name_ = 0;
};

// Thin adapters, so that the template takes plain functions of one fixed signature
// whatever the GL header declares.
namespace gl_detail {
inline void GenBuffers(GLsizei n, GLuint* names) {
  glGenBuffers(n, names);
}
inline void DeleteBuffers(GLsizei n, const GLuint* names) {
  glDeleteBuffers(n, names);
}
inline void GenVertexArrays(GLsizei n, GLuint* names) {
  glGenVertexArrays(n, names);
}
inline void DeleteVertexArrays(GLsizei n, const GLuint* names) {
  glDeleteVertexArrays(n, names);
}
inline void GenTextures(GLsizei n, GLuint* names) {
  glGenTextures(n, names);
}
inline void DeleteTextures(GLsizei n, const GLuint* names) {
  glDeleteTextures(n, names);
}
inline void GenRenderbuffers(GLsizei n, GLuint* names) {
  glGenRenderbuffers(n, names);
}
inline void DeleteRenderbuffers(GLsizei n, const GLuint* names) {
  glDeleteRenderbuffers(n, names);
}
inline void GenFramebuffers(GLsizei n, GLuint* names) {
  glGenFramebuffers(n, names);
}
inline void DeleteFramebuffers(GLsizei n, const GLuint* names) {
  glDeleteFramebuffers(n, names);
}
}  // namespace gl_detail

using GlBuffer = GlName<gl_detail::GenBuffers, gl_detail::DeleteBuffers>;
using GlVertexArray = GlName<gl_detail::GenVertexArrays, gl_detail::DeleteVertexArrays>;
using GlTexture = GlName<gl_detail::GenTextures, gl_detail::DeleteTextures>;
using GlRenderbuffer = GlName<gl_detail::GenRenderbuffers, gl_detail::DeleteRenderbuffers>;
using GlFramebuffer = GlName<gl_detail::GenFramebuffers, gl_detail::DeleteFramebuffers>;

}  // namespace vtol::render
