#include "ts/render/gl/gl_renderer.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "gl_api.h"
#include "gl_mesh.h"
#include "gl_program.h"
#include "gl_target.h"

namespace ts::render::gl {
namespace {

class GlRenderer final : public Renderer {
 public:
  Result<std::unique_ptr<ShaderProgram>> CreateProgram(const ShaderSpec& spec) override {
    auto program = GlProgram::Create(spec);
    if (!program.ok()) return program.status();
    return std::unique_ptr<ShaderProgram>(std::move(*program));
  }

  Result<std::unique_ptr<Mesh>> CreateMesh(std::span<const VertexAttribute> layout,
                                           std::size_t vertex_count) override {
    auto mesh = GlMesh::Create(layout, vertex_count);
    if (!mesh.ok()) return mesh.status();
    return std::unique_ptr<Mesh>(std::move(*mesh));
  }

  Result<std::unique_ptr<RenderTarget>> CreateTarget(int width, int height) override {
    auto target = GlTarget::Create(width, height);
    if (!target.ok()) return target.status();
    return std::unique_ptr<RenderTarget>(std::move(*target));
  }

  void BindTarget(RenderTarget& target) override {
    auto* gl_target = dynamic_cast<GlTarget*>(&target);
    if (gl_target == nullptr) return;
    glBindFramebuffer(GL_FRAMEBUFFER, gl_target->framebuffer());
    glViewport(0, 0, gl_target->width(), gl_target->height());
  }

  void BindWindow(int width, int height) override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
  }

  void Clear(const glm::vec3& colour) override {
    // A previous draw may have left depth writes off, which would keep glClear off the depth buffer.
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(colour.r, colour.g, colour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  Status Draw(ShaderProgram& program, Mesh& mesh, const DrawState& state) override {
    return DrawRange(program, mesh, state, 0, std::numeric_limits<std::size_t>::max() / 3);
  }

  Status DrawRange(ShaderProgram& program, Mesh& mesh, const DrawState& state, std::size_t first_triangle,
                   std::size_t triangle_count) override {
    auto* gl_program = dynamic_cast<GlProgram*>(&program);
    auto* gl_mesh = dynamic_cast<GlMesh*>(&mesh);
    if (gl_program == nullptr || gl_mesh == nullptr) {
      return Status::Internal("a program or mesh from another renderer was drawn with the GL renderer");
    }
    const auto total = static_cast<std::size_t>(gl_mesh->index_count());
    const std::size_t first = std::min(first_triangle * 3, total);
    const std::size_t count = std::min(triangle_count * 3, total - first);
    if (count == 0) return Status::Ok();
    state.depth_test ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(state.depth_write ? GL_TRUE : GL_FALSE);
    if (state.alpha_blend) {
      glEnable(GL_BLEND);
      // Colour blends over what is there; alpha accumulates coverage, so a read-back is opaque.
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
      glDisable(GL_BLEND);
    }
    if (state.cull_back_faces) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    } else {
      glDisable(GL_CULL_FACE);
    }
    glUseProgram(gl_program->id());
    TS_RETURN_IF_ERROR(gl_mesh->BindFor(*gl_program));
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
    glBindVertexArray(0);
    if (std::string errors = TakeGlErrors(); !errors.empty()) {
      return Status::Internal("drawing with shader '" + gl_program->spec().name + "': GL error " + errors);
    }
    return Status::Ok();
  }

  Result<Image> ReadPixels(RenderTarget& target) override {
    auto* gl_target = dynamic_cast<GlTarget*>(&target);
    if (gl_target == nullptr) return Status::Internal("a render target from another renderer was read");
    Image image;
    image.width = gl_target->width();
    image.height = gl_target->height();
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(image.height));
    glBindFramebuffer(GL_FRAMEBUFFER, gl_target->framebuffer());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    if (std::string errors = TakeGlErrors(); !errors.empty()) {
      return Status::Internal("reading pixels: GL error " + errors);
    }
    // GL counts rows from the bottom; images count from the top.
    image.rgba.resize(bottom_up.size());
    for (int y = 0; y < image.height; ++y) {
      std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                  bottom_up.data() + static_cast<std::size_t>(image.height - 1 - y) * row, row);
    }
    return image;
  }
};

}  // namespace

std::string TakeGlErrors() {
  std::string out;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    const char* name = "GL error";
    switch (error) {
      case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
      case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
      case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
      case GL_INVALID_FRAMEBUFFER_OPERATION: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
      case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
      default: break;
    }
    out += (out.empty() ? "" : ", ") + std::string(name);
  }
  return out;
}

std::string DescribeCurrentContext() {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (version == nullptr) return "no OpenGL context";
  return std::string("OpenGL ") + version + " (" + (renderer ? renderer : "unknown renderer") + ")";
}

Result<std::unique_ptr<Renderer>> CreateGlRenderer() {
  if (glGetString(GL_VERSION) == nullptr) {
    return Status::Unavailable("no OpenGL context is current");
  }
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    return Status::Unavailable("OpenGL 3.3 is needed, the context offers " + DescribeCurrentContext());
  }
  TakeGlErrors();  // start clean: errors of whoever made the context are not ours
  return std::unique_ptr<Renderer>(new GlRenderer());
}

}  // namespace ts::render::gl
