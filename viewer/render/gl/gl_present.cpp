#include <string>

#include "gl_api.h"
#include "gl_target.h"
#include "ts/render/gl/present.h"

namespace ts::render::gl {

Status CopyColourInto(RenderTarget& from, RenderTarget* to, int x, int y, int to_width, int to_height) {
  auto* source = dynamic_cast<GlTarget*>(&from);
  auto* dest = to != nullptr ? dynamic_cast<GlTarget*>(to) : nullptr;
  if (source == nullptr || (to != nullptr && dest == nullptr)) {
    return Status::Internal("a render target of another renderer was given to CopyColourInto");
  }
  TakeGlErrors();
  const GLuint dest_framebuffer = dest != nullptr ? dest->framebuffer() : 0;
  const int w = source->width(), h = source->height();
  const int bottom = to_height - y - h;  // GL's window coordinates start at the bottom left
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dest_framebuffer);
  glBlitFramebuffer(0, 0, w, h, x, bottom, x + w, bottom + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, dest_framebuffer);
  glViewport(0, 0, to_width, to_height);
  const std::string errors = TakeGlErrors();
  if (!errors.empty()) return Status::Unavailable("copying a render target's colour: GL error " + errors);
  return Status::Ok();
}

}  // namespace ts::render::gl
