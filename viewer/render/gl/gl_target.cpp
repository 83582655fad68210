#include "gl_target.h"

#include <fmt/format.h>

#include <string>

namespace ts::render::gl {

Result<std::unique_ptr<GlTarget>> GlTarget::Create(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || height < 1 || width > max_size || height > max_size) {
    return Status::InvalidArgument("render target " + std::to_string(width) + "x" + std::to_string(height) +
                                   " is outside 1.." + std::to_string(max_size) + " per side");
  }
  std::unique_ptr<GlTarget> target(new GlTarget());
  target->width_ = width;
  target->height_ = height;
  glGenFramebuffers(1, &target->framebuffer_);
  glGenTextures(1, &target->colour_);
  glGenRenderbuffers(1, &target->depth_);
  glBindTexture(GL_TEXTURE_2D, target->colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, target->depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, target->framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target->colour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, target->depth_);
  const GLenum complete = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (complete != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Unavailable(fmt::format("framebuffer incomplete (status 0x{:04x})", complete));
  }
  if (std::string errors = TakeGlErrors(); !errors.empty()) {
    return Status::Internal("creating a render target: GL error " + errors);
  }
  return target;
}

GlTarget::~GlTarget() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
}

}  // namespace ts::render::gl
