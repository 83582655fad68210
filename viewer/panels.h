// Every panel of the window drawn in its place of the layout (panel_layout.h): the HUD (status,
// timeline, cross-section, F1 keys; hud.h), and down the right column the effects, sensors and
// viewpoints panels, each stacked under the one above as it was last drawn; they give way to the
// F1 list. Shared by the window and by offscreen frames with --panels. Render thread, between
// ImGui::NewFrame and ImGui::Render.
#pragma once

#include <string>

#include "effects_panel.h"
#include "hud.h"
#include "sensor_panel.h"
#include "viewpoint_panel.h"
#include "viewpoints.h"

namespace ts::viewer {

struct PanelsDrawn {
  HudActions hud;
  ViewpointActions viewpoints;
  bool effects_changed = false;  // the caller applies `effects`
  bool sensor_marks_changed = false;  // the effects panel's sensor marks box, or a pick
};

// `view` without its layout and section box: they are set here from view.width, view.height and
// view.ui_scale.
PanelsDrawn DrawPanels(HudView view, EffectsChoice& effects, SensorPanel& sensors, const Viewpoints& viewpoints,
                       std::size_t tour_keys, const std::string& viewpoint_note);

}  // namespace ts::viewer
