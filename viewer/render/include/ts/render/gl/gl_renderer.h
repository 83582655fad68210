// The OpenGL 3.3 core backend of ts::render::Renderer.
//
// REQUIRES: an OpenGL 3.3 (or newer) core context is current on the calling thread, and stays
// current on it for the Renderer's lifetime. Creating the context (a GLFW window, a hidden window
// under Xvfb, EGL) is the application's business, not the renderer's.
#pragma once

#include <memory>
#include <string>

#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render::gl {

// kUnavailable when no context is current or it offers less than OpenGL 3.3.
Result<std::unique_ptr<Renderer>> CreateGlRenderer();

// "OpenGL <version> (<renderer>)" of the current context, for logs.
std::string DescribeCurrentContext();

}  // namespace ts::render::gl
