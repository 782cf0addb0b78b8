#include "render/shader_program.h"

#include <vector>

#include "render/error.h"

namespace vtol::render {
namespace {

std::string InfoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> text(static_cast<size_t>(length) + 1, '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, text.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, text.data());
  }
  return text.data();
}

GLuint Compile(const std::string& name, GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(shader, false);
    glDeleteShader(shader);
    throw Error("shader '" + name + (stage == GL_VERTEX_SHADER ? "' (vertex)" : "' (fragment)") +
                " does not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const std::string& vertex_source,
                             const std::string& fragment_source) {
  const GLuint vertex = Compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = Compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);  // flagged; freed with the program
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(program_, true);
    glDeleteProgram(program_);
    throw Error("shader '" + name + "' does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  glDeleteProgram(program_);
}

void ShaderProgram::Set(const char* name, float value) const {
  glUniform1f(Location(name), value);
}
void ShaderProgram::Set(const char* name, int value) const {
  glUniform1i(Location(name), value);
}
void ShaderProgram::Set(const char* name, const Vec2f& value) const {
  glUniform2fv(Location(name), 1, value.data());
}
void ShaderProgram::Set(const char* name, const Vec3f& value) const {
  glUniform3fv(Location(name), 1, value.data());
}
void ShaderProgram::Set(const char* name, const Vec4f& value) const {
  glUniform4fv(Location(name), 1, value.data());
}
void ShaderProgram::Set(const char* name, const Mat4f& value) const {
  // Eigen is column-major by default, as GL expects.
  glUniformMatrix4fv(Location(name), 1, GL_FALSE, value.data());
}

}  // namespace vtol::render
