#include "panels.h"

#include <vector>

#include <imgui.h>

#include "panel_layout.h"
#include "panel_place.h"

namespace ts::viewer {

PanelsDrawn DrawPanels(HudView view, EffectsChoice& effects, SensorPanel& sensors, const Viewpoints& viewpoints,
                       std::size_t tour_keys, const std::string& viewpoint_note) {
  PanelsDrawn out;
  view.layout = LayoutPanels(static_cast<float>(view.width), static_cast<float>(view.height), view.ui_scale);
  static constexpr const char* kRight[] = {"effects", "cross-section", "sensors", "viewpoints"};
  std::vector<float> heights;
  for (const char* name : kRight) heights.push_back(view.show_keys ? 0.0f : DrawnHeight(name));
  // While the F1 list is shown nothing fits (a minimum no column reaches): the column gives way.
  const float min_h = view.show_keys ? 1e9f : ImGui::GetFrameHeight();
  const std::vector<PanelBox> right = StackPanels(view.layout.right, heights, view.layout.gap, min_h);
  view.section_box = right[1];
  out.hud = DrawHud(view);
  const bool marks_were = effects.sensor_marks;
  out.effects_changed = DrawEffectsPanel(effects, right[0]);
  out.sensor_marks_changed = effects.sensor_marks != marks_were;
  sensors.Poll();
  if (right[2].h > 0) {
    PlaceNextPanel(right[2], Align::kRight);
    if (sensors.Draw(view.time_s)) out.sensor_marks_changed = true;
  }
  if (right[3].h > 0) {
    PlaceNextPanel(right[3], Align::kRight);
    out.viewpoints = DrawViewpointPanel(viewpoints, tour_keys, viewpoint_note);
  }
  return out;
}

}  // namespace ts::viewer
