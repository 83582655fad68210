#include "ts/render/gl/gl_image_texture.h"

#include "gl_api.h"

namespace ts::render::gl {

ImageTexture::~ImageTexture() {
  if (name_ != 0) {
    const GLuint name = name_;
    glDeleteTextures(1, &name);
  }
}

Status ImageTexture::Upload(const Image& image) {
  if (image.width < 1 || image.height < 1) return Status::InvalidArgument("an empty image has no texture");
  if (name_ == 0) {
    GLuint name = 0;
    glGenTextures(1, &name);
    name_ = name;
  }
  glBindTexture(GL_TEXTURE_2D, name_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Top row first, as ImGui's texture coordinates (0, 0) at the top left expect.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, 0);
  width_ = image.width;
  height_ = image.height;
  if (std::string errors = TakeGlErrors(); !errors.empty()) return Status::Unavailable("texture upload: " + errors);
  return Status::Ok();
}

}  // namespace ts::render::gl
