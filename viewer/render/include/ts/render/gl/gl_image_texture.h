// An Image (renderer.h) as an OpenGL texture, for drawing a CPU-drawn plot (plot_canvas.h) in a
// Dear ImGui window: ImGui's OpenGL 3 backend takes the texture's name as its ImTextureID.
//
// REQUIRES: the OpenGL context current on the thread that creates, updates and destroys it (the
// same as the Renderer's). Not thread-safe.
#pragma once

#include <cstdint>
#include <memory>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render::gl {

class ImageTexture {
 public:
  ImageTexture() = default;
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  // Replaces the texture's pixels (and size) with `image`'s, linearly filtered. kUnavailable with
  // the GL errors when the upload fails.
  Status Upload(const Image& image);
  // 0 before the first Upload.
  std::uint32_t name() const { return name_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::uint32_t name_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace ts::render::gl
