#include "panel_place.h"

#include <imgui.h>
#include <imgui_internal.h>

namespace ts::viewer {

void PlaceNextPanel(const PanelBox& box, Align align) {
  const bool right = align == Align::kRight;
  ImGui::SetNextWindowPos(ImVec2(right ? box.x + box.w : box.x, box.y), ImGuiCond_Always,
                          ImVec2(right ? 1.0f : 0.0f, 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(box.w, box.h));
}

void PlaceNextPanelExactly(const PanelBox& box) {
  ImGui::SetNextWindowPos(ImVec2(box.x, box.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(box.w, box.h), ImGuiCond_Always);
}

float DrawnHeight(const char* name) {
  // imgui_internal: the window's size as of its last Begin (Dear ImGui 1.86 has no public query by
  // name); the stack needs it to put the next panel under it.
  const ImGuiWindow* window = ImGui::FindWindowByName(name);
  if (window == nullptr || !window->WasActive) return 0;
  return window->Size.y;
}

}  // namespace ts::viewer
