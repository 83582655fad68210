#include "effects_panel.h"

#include <imgui.h>

#include "panel_place.h"

namespace ts::viewer {

bool DrawEffectsPanel(EffectsChoice& choice, const PanelBox& box) {
  render::RenderOptions& o = choice.options;
  bool changed = false;
  if (box.h <= 0) return false;
  PlaceNextPanel(box, Align::kRight);
  // Folded at first in a short window: the cross-section panel under it matters more there.
  const float scale = ImGui::GetFontSize() / 13.0f;
  ImGui::SetNextWindowCollapsed(ImGui::GetIO().DisplaySize.y < 720.0f * scale, ImGuiCond_FirstUseEver);
  ImGui::Begin("effects", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(0.45f * box.w);  // the labels stay inside the column
  changed |= ImGui::Checkbox("smoke and flames", &o.smoke);
  changed |= ImGui::Checkbox("flame particles", &choice.particles);
  changed |= ImGui::Checkbox("lamps dimmed by the smoke", &o.lamps_follow_smoke);
  changed |= ImGui::Checkbox("fire light", &o.fire_light);
  changed |= ImGui::Checkbox("distance markers (M)", &o.markers);
  changed |= ImGui::Checkbox("sensor marks (N)", &choice.sensor_marks);
  bool full = o.quality == render::Quality::kFull;
  if (ImGui::Checkbox("full quality (slower)", &full)) {
    o.quality = full ? render::Quality::kFull : render::Quality::kFast;
    changed = true;
  }
  if (!full) {
    changed |= ImGui::SliderInt("smoke at 1/N size", &o.volume_scale, 1, 4);
    changed |= ImGui::Checkbox("tunnel light per vertex", &o.vertex_light);
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return changed;
}

}  // namespace ts::viewer
