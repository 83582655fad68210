// Dear ImGui on a GLFW window, as every window of the viewer sets it up (the single view and the
// split view): the content scale it draws at, and the context that lives as long as the window.
// Not thread-safe: the render thread only.
#pragma once

struct GLFWwindow;

namespace ts::viewer {

// The window's content scale (1 on an ordinary screen, 2 on a high-density one), the larger axis.
float ContentScale(GLFWwindow* window);

class ImGuiGuard {
 public:
  // `ui_scale`: the content scale; the font is rasterised at that size (sharp, not stretched) and
  // the style's paddings and sizes are scaled with it.
  ImGuiGuard(GLFWwindow* window, float ui_scale);
  ~ImGuiGuard();
  ImGuiGuard(const ImGuiGuard&) = delete;
  ImGuiGuard& operator=(const ImGuiGuard&) = delete;
};

}  // namespace ts::viewer
