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
    bound_ = {&target, gl_target->width(), gl_target->height()};
  }

  void BindWindow(int width, int height) override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    bound_ = {nullptr, width, height};
  }

  Binding bound() const override { return bound_; }

  Status CopyDepth(const Binding& from, RenderTarget& to) override {
    auto* source = dynamic_cast<GlTarget*>(from.target);
    auto* dest = dynamic_cast<GlTarget*>(&to);
    if (dest == nullptr || (from.target != nullptr && source == nullptr)) {
      return Status::Internal("a render target from another renderer was given to CopyDepth");
    }
    TakeGlErrors();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source != nullptr ? source->framebuffer() : 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dest->framebuffer());
    glBlitFramebuffer(0, 0, from.width, from.height, 0, 0, dest->width(), dest->height(), GL_DEPTH_BUFFER_BIT,
                      GL_NEAREST);
    const std::string errors = TakeGlErrors();
    BindTarget(to);
    if (!errors.empty()) return Status::Unavailable("copying depth between framebuffers: GL error " + errors);
    return Status::Ok();
  }

  void BindTargetTexture(RenderTarget& target, int unit) override {
    auto* gl_target = dynamic_cast<GlTarget*>(&target);
    if (gl_target == nullptr || unit < 0 || unit > 7) return;
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, gl_target->colour_texture());
    glActiveTexture(GL_TEXTURE0);
  }

  void Finish() override { glFinish(); }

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
    switch (state.blend) {
      case Blend::kNone: glDisable(GL_BLEND); break;
      case Blend::kOver:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        break;
      case Blend::kLayer:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
        break;
      case Blend::kComposite:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA, GL_ZERO, GL_ONE);
        break;
      case Blend::kGlow:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        break;
      case Blend::kGlowLayer:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
        break;
    }
    if (state.scissor) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(state.scissor->x, state.scissor->y, state.scissor->width, state.scissor->height);
    } else {
      glDisable(GL_SCISSOR_TEST);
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
    glDisable(GL_SCISSOR_TEST);  // a later blit or clear must not be cut by this draw's scissor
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
    image.rgba.resize(row * static_cast<std::size_t>(image.height));
    glBindFramebuffer(GL_FRAMEBUFFER, gl_target->framebuffer());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    if (std::string errors = TakeGlErrors(); !errors.empty()) {
      return Status::Internal("reading pixels: GL error " + errors);
    }
    // GL counts rows from the bottom; images count from the top. Flipped in place: no second
    // frame-sized buffer per read.
    std::vector<std::uint8_t> swap(row);
    for (int y = 0; y < image.height / 2; ++y) {
      std::uint8_t* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
      std::uint8_t* b = image.rgba.data() + static_cast<std::size_t>(image.height - 1 - y) * row;
      std::memcpy(swap.data(), a, row);
      std::memcpy(a, b, row);
      std::memcpy(b, swap.data(), row);
    }
    // The binding drawing had goes back (ReadPixels may come between a target's draws).
    if (bound_.target != &target && bound_.width > 0) Rebind(bound_);
    return image;
  }

 private:
  Binding bound_;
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
