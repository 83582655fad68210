// Puts a render target's picture into a part of another picture (the window's framebuffer or a
// larger target): how a picture drawn in parts (the split view of two experiments, each half its
// own scene and target) is put together without a read-back.
//
// REQUIRES: the OpenGL context the targets were made in is current. Leaves the destination bound
// for drawing with a viewport of its whole size (for the GUI drawn over it); the Renderer's own
// idea of what is bound is not updated: Rebind or Bind* before drawing with it again.
#pragma once

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render::gl {

// Copies `from`'s colour, at its size, into `to` (nullptr: the window's framebuffer) of
// to_width x to_height pixels, with its top left `x`, `y` pixels from the destination's top left.
// kInternal for a target of another backend, kUnavailable on a GL error.
Status CopyColourInto(RenderTarget& from, RenderTarget* to, int x, int y, int to_width, int to_height);

}  // namespace ts::render::gl
