// SPDX-License-Identifier: MIT
#include "render/ellipse_renderer.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

namespace ovaldem::render {

namespace {

// Each quad covers the ellipse plus an anti-aliasing margin. The fragment
// shader takes the implicit function f = (x/a)^2 + (y/b)^2 - 1 in the body
// frame and divides by its gradient: a signed distance to the edge in
// pixels, accurate near the edge, which sets the coverage (alpha).
constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 shape;   // cx, cy, a, b [px]
layout(location = 2) in vec2 dir;     // cos, sin of the long axis
layout(location = 3) in vec3 color;
uniform vec2 viewport;
out vec2 local;
flat out vec2 semi;
flat out vec3 fill;
void main() {
  vec2 reach = shape.zw + vec2(1.5);
  local = corner * reach;
  vec2 p = shape.xy + vec2(dir.x * local.x - dir.y * local.y, dir.y * local.x + dir.x * local.y);
  gl_Position = vec4(p / viewport * 2.0 - 1.0, 0.0, 1.0);
  semi = shape.zw;
  fill = color;
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 local;
flat in vec2 semi;
flat in vec3 fill;
uniform float outline;        // [px]; 0: none
uniform vec3 outline_color;
out vec4 frag;
void main() {
  vec2 q = local / semi;
  float f = dot(q, q) - 1.0;
  vec2 grad = 2.0 * local / (semi * semi);
  float d = f / max(length(grad), 1e-6);   // signed distance to the edge [px]
  float alpha = clamp(0.5 - d, 0.0, 1.0);
  if (alpha <= 0.0) discard;
  vec3 c = fill;
  if (outline > 0.0) c = mix(fill, outline_color, clamp(d + outline + 0.5, 0.0, 1.0));
  frag = vec4(c * alpha, alpha);            // premultiplied
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

}  // namespace

struct EllipseRenderer::Impl {
  GLuint program = 0, vao = 0, corners = 0, instances = 0;
  GLint viewport = -1, outline = -1, outline_color = -1;
  // The off-screen target, kept while frames keep their size.
  GLuint fbo = 0, color = 0;
  int fbo_width = 0, fbo_height = 0;
  std::vector<std::uint8_t> readback;
  void target(int width, int height) {
    if (fbo && width == fbo_width && height == fbo_height) {
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      return;
    }
    release_target();
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release_target();
      throw std::runtime_error("renderer: cannot create the off-screen framebuffer");
    }
    fbo_width = width;
    fbo_height = height;
  }
  void release_target() {
    if (color) glDeleteRenderbuffers(1, &color);
    if (fbo) glDeleteFramebuffers(1, &fbo);
    color = fbo = 0;
    fbo_width = fbo_height = 0;
  }
  ~Impl() {
    release_target();
    if (instances) glDeleteBuffers(1, &instances);
    if (corners) glDeleteBuffers(1, &corners);
    if (vao) glDeleteVertexArrays(1, &vao);
    if (program) glDeleteProgram(program);
  }
};

EllipseRenderer::EllipseRenderer(GlContext&) : impl_(std::make_unique<Impl>()) {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
  impl_->program = glCreateProgram();
  glAttachShader(impl_->program, vs);
  glAttachShader(impl_->program, fs);
  glLinkProgram(impl_->program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(impl_->program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader program does not link");
  impl_->viewport = glGetUniformLocation(impl_->program, "viewport");
  impl_->outline = glGetUniformLocation(impl_->program, "outline");
  impl_->outline_color = glGetUniformLocation(impl_->program, "outline_color");

  glGenVertexArrays(1, &impl_->vao);
  glBindVertexArray(impl_->vao);
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glGenBuffers(1, &impl_->corners);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->corners);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &impl_->instances);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->instances);
  const GLsizei stride = sizeof(EllipseInstance);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  for (GLuint k = 1; k <= 3; ++k) glVertexAttribDivisor(k, 1);
  glBindVertexArray(0);
}

EllipseRenderer::~EllipseRenderer() = default;

Image EllipseRenderer::draw(int width, int height, Rgb background, const std::vector<EllipseInstance>& ellipses,
                            PixelRect clip, float outline_px, Rgb outline) const {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    std::ostringstream msg;
    msg << "image size " << width << " x " << height << " px is outside 1.." << kMaxSize;
    throw std::invalid_argument(msg.str());
  }
  impl_->target(width, height);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background[0] / 255.0f, background[1] / 255.0f, background[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(clip.x0, clip.y0, clip.x1 - clip.x0, clip.y1 - clip.y0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  glUseProgram(impl_->program);
  glUniform2f(impl_->viewport, static_cast<float>(width), static_cast<float>(height));
  glUniform1f(impl_->outline, outline_px);
  glUniform3f(impl_->outline_color, outline[0] / 255.0f, outline[1] / 255.0f, outline[2] / 255.0f);
  glBindVertexArray(impl_->vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ellipses.size() * sizeof(EllipseInstance)), ellipses.data(),
               GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(ellipses.size()));
  glBindVertexArray(0);

  // Read back bottom-up RGBA, store top-down RGB.
  std::vector<std::uint8_t>& rgba = impl_->readback;
  rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  Image out(width, height, background);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = &rgba[static_cast<std::size_t>(height - 1 - y) * width * 4];
    std::uint8_t* dst = out.at(0, y);
    for (int x = 0; x < width; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return out;
}

}  // namespace ovaldem::render
