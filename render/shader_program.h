// ShaderProgram: compiles and links one vertex + fragment GLSL pair and owns the program.
// Compile or link failures are bugs in our shaders, reported as Error with the GL log.
#pragma once

#include <string>

#include "render/gl.h"
#include "render/math.h"

namespace vtol::render {

class ShaderProgram {
 public:
  ShaderProgram(const std::string& name, const std::string& vertex_source,
                const std::string& fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void Use() const { glUseProgram(program_); }
  // Setters act on the program in use; unknown names are ignored, as GL does.
  void Set(const char* name, float value) const;
  void Set(const char* name, int value) const;
  void Set(const char* name, const Vec2f& value) const;
  void Set(const char* name, const Vec3f& value) const;
  void Set(const char* name, const Vec4f& value) const;
  void Set(const char* name, const Mat4f& value) const;

 private:
  GLint Location(const char* name) const { return glGetUniformLocation(program_, name); }
  GLuint program_ = 0;
};

}  // namespace vtol::render
