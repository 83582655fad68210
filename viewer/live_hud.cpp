#include "live_hud.h"

#include <imgui.h>

#include <algorithm>

namespace ts::viewer {
namespace {

// The badge's background, strong enough to read over smoke and flames.
ImU32 Background(const LiveMarker& m) {
  if (m.ended) return IM_COL32(70, 70, 70, 220);
  if (!m.riding) return IM_COL32(40, 62, 96, 230);
  if (m.stale) return IM_COL32(196, 112, 0, 235);
  return IM_COL32(176, 18, 18, 235);
}

// The same colour as text on a dark panel.
ImVec4 TextColour(const LiveMarker& m) {
  if (m.ended) return ImVec4(0.75f, 0.75f, 0.75f, 1);
  if (!m.riding) return ImVec4(0.55f, 0.75f, 1, 1);
  if (m.stale) return ImVec4(1, 0.65f, 0.2f, 1);
  return ImVec4(1, 0.35f, 0.3f, 1);
}

}  // namespace

void DrawLiveBadge(const LiveMarker& marker, float left, float right, float width, float ui_scale) {
  if (marker.badge.empty()) return;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImVec2 size = ImGui::CalcTextSize(marker.badge.c_str());
  const float pad = 8 * ui_scale, top = 6 * ui_scale;
  const float dot = marker.riding ? size.y : 0;  // the on-air dot before "LIVE"
  const float total = dot + (dot > 0 ? pad : 0) + size.x;
  const bool fits = right - left >= total + 2 * pad;
  const float x = fits ? 0.5f * (left + right - total) : std::max(pad, 0.5f * (width - total));
  draw->AddRectFilled(ImVec2(x - pad, top), ImVec2(x + total + pad, top + size.y + 2 * pad * 0.75f), Background(marker),
                      4 * ui_scale);
  const float text_y = top + 0.75f * pad;
  if (dot > 0) draw->AddCircleFilled(ImVec2(x + 0.5f * dot, text_y + 0.5f * size.y), 0.35f * dot, IM_COL32_WHITE, 16);
  draw->AddText(ImVec2(x + total - size.x, text_y), IM_COL32_WHITE, marker.badge.c_str());
}

void LiveStatusLine(const LiveMarker& marker) {
  ImGui::PushStyleColor(ImGuiCol_Text, TextColour(marker));
  ImGui::TextWrapped("%s", marker.text.c_str());
  ImGui::PopStyleColor();
}

bool LiveButton(const LiveMarker& marker) {
  if (marker.ended) return false;
  if (marker.riding) {
    ImGui::BeginDisabled();
    ImGui::Button("LIVE");
    ImGui::EndDisabled();
    return false;
  }
  return ImGui::Button("live (End)");
}

}  // namespace ts::viewer
