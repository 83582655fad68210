// The difference section's panel (Dear ImGui): A − B on the section's plane as the server computed
// it, cell by cell on the diverging scale (difference_scale.h), stretched to the panel (a plane
// along the tunnel is far longer than high: its axes say the metres), with the plane's axes in
// metres, the scale bar "ΔT, °C" from −limit to +limit and the largest difference; or what the
// server answered instead (an error, "asking the server ..."). Drawing only. Render thread,
// between ImGui::NewFrame and ImGui::Render.
#pragma once

#include <optional>

#include "difference_worker.h"
#include "options.h"

namespace ts::viewer {

struct DifferencePanelView {
  std::optional<SectionOption> section;    // A's; none: the panel says to choose one
  std::optional<DifferenceAnswer> answer;  // the latest (nullopt: none yet)
  double since_ignition_s = 0;             // A's, now
  int width = 0;                           // of the picture, ImGui's coordinates
  float bottom = 0;                        // the panel's bottom edge
  float ui_scale = 1;
  bool movable = false;     // placed once, then the user's to move and fold (the window)
  float max_height = 1e9f;  // the map shrinks (to a minimum) to keep the panel this tall
};

void DrawDifferencePanel(const DifferencePanelView& view);

}  // namespace ts::viewer
