// The bare OSMesa anchor (Google Benchmark), never run as a test:
//   build/bin/bench_anchor
// BM_BareOsmesaAnchor draws, with raw OpenGL only (of vtolsim's renderer, only its context),
// a scene of comparable cost to one of our frames: a fixed grid of textured, lit triangles
// covering the whole 1280x720 frame, one sample, a float depth buffer and reversed Z,
// read back with glReadPixels, in the renderer's own context (render::GlContext: highest
// core profile, no OSMesa depth or stencil buffers), drawing into an FBO. Its frames/s says how
// fast this machine runs llvmpipe at the moment, so that the renderer's frames/s measured in the
// same run (scripts/render_speed.sh) can be stated as a ratio to it: the VM's speed drifts
// and its cores are shared, so a bare frames/s is not comparable between runs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl.h"
#include "render/gl_context.h"

namespace {

constexpr int kWidth_px = 1280;
constexpr int kHeight_px = 720;
// 160 x 90 cells of two triangles: a fixed 28,800 (not yet matched to the scene's count).
constexpr int kCellsX = 160;
constexpr int kCellsY = 90;
constexpr int kTexture_px = 256;

const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
out vec2 v_uv;
void main() {
  v_normal = a_normal;
  v_uv = a_position.xy * 4.0;
  gl_Position = vec4(a_position.xy, a_position.z, 1.0);
}
)";

// A texture fetch, diffuse and ambient light, haze and an sRGB encoding per pixel: the
// shape of our terrain shading, without its field patchwork.
const char* const kFragment = R"(#version 330 core
in vec3 v_normal;
in vec2 v_uv;
uniform sampler2D u_texture;
uniform vec3 u_sun_dir;
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  float n_dot_l = max(dot(n, u_sun_dir), 0.0);
  vec3 albedo = vec3(0.09, 0.16, 0.04) * (0.7 + 0.6 * texture(u_texture, v_uv).r);
  vec3 color = albedo * (vec3(0.3, 0.35, 0.45) + vec3(2.0, 1.9, 1.8) * n_dot_l);
  color = mix(color, vec3(0.52, 0.6, 0.72), 0.2);
  frag_color = vec4(sqrt(clamp(color, 0.0, 1.0)), 1.0);
}
)";

GLuint Compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("anchor shader does not compile");
  return shader;
}

// The target, program and geometry, in our renderer's context; all GL objects die with it.
class BareScene {
 public:
  BareScene() {
    GLuint renderbuffers[2];
    glGenRenderbuffers(2, renderbuffers);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth_px, kHeight_px);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, kWidth_px, kHeight_px);
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              renderbuffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              renderbuffers[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("anchor framebuffer incomplete");
    }
    glViewport(0, 0, kWidth_px, kHeight_px);

    program_ = glCreateProgram();
    glAttachShader(program_, Compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program_, Compile(GL_FRAGMENT_SHADER, kFragment));
    glLinkProgram(program_);
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "u_texture"), 0);
    glUniform3f(glGetUniformLocation(program_, "u_sun_dir"), -0.37f, 0.79f, 0.49f);

    // A fixed pseudo-random R8 texture, mipmapped, sampled trilinearly like our terrain's.
    std::vector<uint8_t> texels(kTexture_px * kTexture_px);
    uint32_t state = 12345u;
    for (uint8_t& texel : texels) {
      state = state * 1664525u + 1013904223u;
      texel = static_cast<uint8_t>(state >> 24);
    }
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kTexture_px, kTexture_px, 0, GL_RED, GL_UNSIGNED_BYTE,
                 texels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    // The grid in normalized device coordinates, each vertex with a tilted normal.
    std::vector<float> vertices;
    for (int j = 0; j <= kCellsY; ++j) {
      for (int i = 0; i <= kCellsX; ++i) {
        const float x = -1.0f + 2.0f * static_cast<float>(i) / kCellsX;
        const float y = -1.0f + 2.0f * static_cast<float>(j) / kCellsY;
        const float nx = 0.3f * std::sin(7.0f * x), nz = 0.3f * std::cos(5.0f * y);
        vertices.insert(vertices.end(), {x, y, 0.5f, nx, 1.0f, nz});
      }
    }
    std::vector<unsigned> indices;
    for (int j = 0; j < kCellsY; ++j) {
      for (int i = 0; i < kCellsX; ++i) {
        const auto a = static_cast<unsigned>(j * (kCellsX + 1) + i);
        const auto b = a + 1, c = a + static_cast<unsigned>(kCellsX + 1), d = c + 1;
        indices.insert(indices.end(), {a, b, d, a, d, c});
      }
    }
    index_count_ = static_cast<GLsizei>(indices.size());
    GLuint vao = 0, buffers[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(),
                 GL_STATIC_DRAW);
    constexpr GLsizei kStride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);  // reversed Z, as ours
    glClearDepth(0.0);
    pixels_.resize(static_cast<size_t>(kWidth_px) * kHeight_px * 4);
  }

  // One frame: clear depth, draw every triangle, read the colour back.
  const uint8_t* Frame() {
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, kWidth_px, kHeight_px, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
    return pixels_.data();
  }

 private:
  // Our renderer's context (highest core profile, reversed-Z clip convention), so that the
  // anchor runs under the same settings; first, so that it outlives every GL object.
  vtol::render::GlContext context_;
  GLuint program_ = 0;
  GLsizei index_count_ = 0;
  std::vector<uint8_t> pixels_;
};

void BM_BareOsmesaAnchor(benchmark::State& state) {
  BareScene scene;
  scene.Frame();  // shaders compile lazily: not part of the steady loop
  for (auto _ : state) benchmark::DoNotOptimize(scene.Frame());
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareOsmesaAnchor)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
