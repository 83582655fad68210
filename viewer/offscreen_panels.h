// The window's panels (panels.h) over an offscreen frame (--offscreen --panels): a Dear ImGui
// context of its own on the current OpenGL context, the display the frame's size, drawn a few
// times so that auto-sized and stacked panels settle, the last into the bound target. Lets the
// layout be looked at, and tested, at any size without a window. Render thread only.
#pragma once

#include <memory>

#include "effects_panel.h"
#include "hud.h"
#include "sensor_panel.h"
#include "ts/status.h"

namespace ts::viewer {

class OffscreenPanels {
 public:
  // REQUIRES: a current OpenGL 3.3 context.
  static Result<std::unique_ptr<OffscreenPanels>> Create(float ui_scale);
  ~OffscreenPanels();
  OffscreenPanels(const OffscreenPanels&) = delete;
  OffscreenPanels& operator=(const OffscreenPanels&) = delete;

  // Draws the panels of `view` (view.width x view.height) into the bound framebuffer.
  void Draw(const HudView& view, EffectsChoice& effects, SensorPanel& sensors);

 private:
  OffscreenPanels() = default;
};

}  // namespace ts::viewer
