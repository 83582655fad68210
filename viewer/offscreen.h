// One frame without a visible window: a hidden GLFW window under an X server (or a headless EGL
// context without one), a framebuffer object of the requested size, read back and written as PNG.
// Blocks until the frame is written. Use from one thread.
#pragma once

#include <filesystem>

#include "options.h"
#include "session.h"
#include "ts/status.h"

namespace ts::viewer {

// Renders `session`'s experiment at options.time_s (default: its start) from InitialCamera, at
// options.width x options.height, into the PNG `out`.
Status RenderOffscreen(Session& session, const ViewerOptions& options, const std::filesystem::path& out);

}  // namespace ts::viewer
