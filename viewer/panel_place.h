// Puts the next Dear ImGui window into a box of the panel layout (panel_layout.h): at the box's
// top left, or its top right for the right column, and never larger than the box (longer content
// scrolls), so that the layout's promise of no overlap holds for what is drawn. Render thread,
// between ImGui::NewFrame and ImGui::Render.
#pragma once

#include "panel_layout.h"

namespace ts::viewer {

enum class Align { kLeft, kRight };

// Call just before ImGui::Begin. The window keeps its own (auto-fitted) size within the box.
void PlaceNextPanel(const PanelBox& box, Align align);
// The window is exactly the box.
void PlaceNextPanelExactly(const PanelBox& box);

// The height of the ImGui window `name` as last drawn (its title bar alone when folded); 0 before
// its first frame.
float DrawnHeight(const char* name);

}  // namespace ts::viewer
