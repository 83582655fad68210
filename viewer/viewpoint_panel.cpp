#include "viewpoint_panel.h"

#include <imgui.h>

namespace ts::viewer {

ViewpointActions MergeActions(ViewpointActions a, const ViewpointActions& b) {
  if (b.save_slot) a.save_slot = b.save_slot;
  if (b.recall_slot) a.recall_slot = b.recall_slot;
  a.add_tour_key = a.add_tour_key || b.add_tour_key;
  a.write_tour = a.write_tour || b.write_tour;
  return a;
}

ViewpointActions DrawViewpointPanel(const Viewpoints& viewpoints, std::size_t tour_keys, const std::string& note) {
  ViewpointActions actions;
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  ImGui::Begin("viewpoints", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  for (int slot = 1; slot <= kViewpointSlots; ++slot) {
    ImGui::PushID(slot);
    const auto& v = viewpoints.slots[static_cast<std::size_t>(slot) - 1];
    if (ImGui::SmallButton("save")) actions.save_slot = slot;
    ImGui::SameLine();
    if (v) {
      if (ImGui::SmallButton("go")) actions.recall_slot = slot;
      ImGui::SameLine();
      ImGui::Text("%d: x %.1f y %.1f z %.1f m, t = %.1f s", slot, v->position.x, v->position.y, v->position.z, v->t_s);
    } else {
      ImGui::TextDisabled("%d: (Ctrl+%d saves here)", slot, slot);
    }
    ImGui::PopID();
  }
  ImGui::Separator();
  ImGui::Text("tour: %zu keyframes", tour_keys);
  ImGui::SameLine();
  if (ImGui::SmallButton("add (K)")) actions.add_tour_key = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("write (J)")) actions.write_tour = true;
  if (!note.empty()) ImGui::TextUnformatted(note.c_str());
  ImGui::End();
  return actions;
}

}  // namespace ts::viewer
