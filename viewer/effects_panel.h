// The effects panel (ImGui): switches the renderer's effects and its quality while the viewer
// runs — smoke and flames, the flame particles, lamps dimmed by the smoke, the fire's light, the
// distance markers, the sensor marks (N), full or fast quality. Render thread only (ImGui); holds
// nothing.
#pragma once

#include "panel_layout.h"
#include "ts/render/render_options.h"

namespace ts::viewer {

struct EffectsChoice {
  render::RenderOptions options;
  bool particles = true;  // render::Scene::set_particles_enabled
  bool sensor_marks = true;  // the sensors marked in the tunnel (render::Scene::SetSensors)
};

// Draws the panel in `box` (right-aligned; h 0: not drawn); true when the user changed `choice`
// (the caller then applies it).
bool DrawEffectsPanel(EffectsChoice& choice, const PanelBox& box);

}  // namespace ts::viewer
