// Where the window's panels go, from the window's size and its content scale alone, so that no
// panel covers another or reaches past the window's edge at any size from 800x450 to 3840x2160:
// the status panel in a column on the left, the timeline in a strip along the bottom, the effects,
// cross-section, sensors and viewpoints panels stacked in a column on the right, and the F1 key
// list over the middle and the right column (which gives way while it is shown). Pure, thread-safe.
#pragma once

#include <span>
#include <vector>

namespace ts::viewer {

// A rectangle in the window's coordinates (ImGui's): top left and size.
struct PanelBox {
  float x = 0, y = 0, w = 0, h = 0;
};

struct PanelLayout {
  float gap = 8;     // between panels and from the window's edges
  PanelBox status;   // left column
  PanelBox timeline;  // bottom strip
  PanelBox right;    // right column, for StackPanels
  PanelBox keys;     // the F1 list
};

// `ui_scale` is the window's content scale (1 on an ordinary screen, 2 on a high-density one).
// REQUIRES: width, height > 0, ui_scale > 0.
PanelLayout LayoutPanels(float width, float height, float ui_scale);

// Boxes for panels stacked top down in `column`, as wide as the column: each starts under the
// ones above as tall as `heights` says (their last drawn heights; 0 when not drawn yet: the rest
// of the column) and may grow to the column's bottom (h is that room: a panel that grows pushes
// the next ones down on the next frame). A panel with less than `min_h` left gets h = 0: it is
// not drawn. Panels whose heights are at most `heights` never overlap.
std::vector<PanelBox> StackPanels(const PanelBox& column, std::span<const float> heights, float gap, float min_h);

bool Overlaps(const PanelBox& a, const PanelBox& b);
bool Inside(const PanelBox& box, float width, float height);

}  // namespace ts::viewer
