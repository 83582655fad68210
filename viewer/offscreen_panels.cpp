#include "offscreen_panels.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "panels.h"

namespace ts::viewer {
namespace {

// Frames drawn before the one kept: a panel's height is known after its first frame and the
// right column stacks on last frame's heights, four panels deep.
constexpr int kSettleFrames = 6;

}  // namespace

Result<std::unique_ptr<OffscreenPanels>> OffscreenPanels::Create(float ui_scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  if (ui_scale != 1.0f) {
    ImFontConfig font;
    font.SizePixels = 13.0f * ui_scale;
    io.Fonts->AddFontDefault(&font);
    ImGui::GetStyle().ScaleAllSizes(ui_scale);
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    return Status::Unavailable("--panels: Dear ImGui's OpenGL 3 backend did not start");
  }
  return std::unique_ptr<OffscreenPanels>(new OffscreenPanels());
}

OffscreenPanels::~OffscreenPanels() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void OffscreenPanels::Draw(const HudView& view, EffectsChoice& effects, SensorPanel& sensors) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(view.width), static_cast<float>(view.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 30.0f;
  const Viewpoints none;
  for (int i = 0; i <= kSettleFrames; ++i) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    DrawPanels(view, effects, sensors, none, 0, "");
    ImGui::Render();
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace ts::viewer
