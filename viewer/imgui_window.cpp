#include "imgui_window.h"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace ts::viewer {

float ContentScale(GLFWwindow* window) {
  float x = 1, y = 1;
  glfwGetWindowContentScale(window, &x, &y);
  const float s = std::max(x, y);
  return s > 0 ? s : 1.0f;
}

ImGuiGuard::ImGuiGuard(GLFWwindow* window, float ui_scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the viewer runs
  ImGui::StyleColorsDark();
  if (ui_scale != 1.0f) {
    ImFontConfig font;
    font.SizePixels = 13.0f * ui_scale;
    ImGui::GetIO().Fonts->AddFontDefault(&font);
    ImGui::GetStyle().ScaleAllSizes(ui_scale);
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains the viewer's own callbacks
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiGuard::~ImGuiGuard() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace ts::viewer
