// Internal: a RenderTarget as a framebuffer object with an RGBA8 colour texture (bilinear, clamped)
// and a 24-bit depth + 8-bit stencil renderbuffer: the format windows usually have, so that depth
// can be blitted between a window and a target.
#pragma once

#include <memory>

#include "gl_api.h"
#include "ts/render/renderer.h"

namespace ts::render::gl {

class GlTarget final : public RenderTarget {
 public:
  // kInvalidArgument for a size outside 1 .. GL_MAX_RENDERBUFFER_SIZE.
  static Result<std::unique_ptr<GlTarget>> Create(int width, int height);
  ~GlTarget() override;
  GlTarget(const GlTarget&) = delete;
  GlTarget& operator=(const GlTarget&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GLuint framebuffer() const { return framebuffer_; }
  GLuint colour_texture() const { return colour_; }

 private:
  GlTarget() = default;
  int width_ = 0, height_ = 0;
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace ts::render::gl
