// The effects panel (ImGui): switches the renderer's effects and its quality while the viewer
// runs — smoke and flames, the flame particles, lamps dimmed by the smoke, the fire's light, the
// distance markers, full or fast quality. Render thread only (ImGui); holds nothing.
#pragma once

#include "ts/render/render_options.h"

namespace ts::viewer {

struct EffectsChoice {
  render::RenderOptions options;
  bool particles = true;  // render::Scene::set_particles_enabled
};

// Draws the panel; true when the user changed `choice` (the caller then applies it).
bool DrawEffectsPanel(EffectsChoice& choice);

}  // namespace ts::viewer
