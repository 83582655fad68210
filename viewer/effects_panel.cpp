#include "effects_panel.h"

#include <imgui.h>

namespace ts::viewer {

bool DrawEffectsPanel(EffectsChoice& choice) {
  render::RenderOptions& o = choice.options;
  bool changed = false;
  // Top right, its right edge 10 px in whatever its width; the sensors and viewpoints panels start
  // folded below it (no panel covers another).
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 10, 10), ImGuiCond_FirstUseEver, ImVec2(1, 0));
  ImGui::Begin("effects", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  changed |= ImGui::Checkbox("smoke and flames", &o.smoke);
  changed |= ImGui::Checkbox("flame particles", &choice.particles);
  changed |= ImGui::Checkbox("lamps dimmed by the smoke", &o.lamps_follow_smoke);
  changed |= ImGui::Checkbox("fire light", &o.fire_light);
  changed |= ImGui::Checkbox("distance markers (M)", &o.markers);
  bool full = o.quality == render::Quality::kFull;
  if (ImGui::Checkbox("full quality (slower)", &full)) {
    o.quality = full ? render::Quality::kFull : render::Quality::kFast;
    changed = true;
  }
  if (!full) {
    changed |= ImGui::SliderInt("smoke at 1/N size", &o.volume_scale, 1, 4);
    changed |= ImGui::Checkbox("tunnel light per vertex", &o.vertex_light);
  }
  ImGui::End();
  return changed;
}

}  // namespace ts::viewer
