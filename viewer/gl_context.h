// OpenGL 3.3 core contexts for the viewer: a GLFW window (visible, or hidden for offscreen
// rendering under an X server), or a headless EGL context (Mesa's surfaceless platform) when
// there is no display at all. The context is current on the creating thread when returned.
//
// Ownership: the context lives as long as the returned object; GL objects must be destroyed first.
// Thread-safety: use from the creating thread only.
#pragma once

#include <memory>
#include <string>

#include "ts/status.h"

struct GLFWwindow;

namespace ts::viewer {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // The window, or null for a headless context.
  virtual GLFWwindow* window() const = 0;
};

// A GLFW window of `width` x `height` with an OpenGL 3.3 core context. kUnavailable when there is
// no display or no such context.
Result<std::unique_ptr<GlContext>> CreateWindowContext(int width, int height, const std::string& title,
                                                       bool visible);

// A window over the whole primary monitor (its current mode) with an OpenGL 3.3 core context: a
// wall tile. kUnavailable as CreateWindowContext, or when there is no monitor.
Result<std::unique_ptr<GlContext>> CreateFullscreenContext(const std::string& title);
// A wall tile's window: fullscreen, vsynced, the cursor hidden, and Esc closes it.
Result<std::unique_ptr<GlContext>> CreateWallContext(const std::string& title);

// A context without any window or display, for rendering into framebuffer objects only.
Result<std::unique_ptr<GlContext>> CreateHeadlessContext();

// Whether an X display is named in the environment.
bool HasDisplay();

}  // namespace ts::viewer
