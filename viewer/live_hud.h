// The live state on the window's Dear ImGui overlay (issue 19; live_edge.h makes the text): a badge
// across the top of the picture ("LIVE · t = 123.4 s · 0.8 s old", red while it rides fresh
// data, amber when the data looks stopped, blue-grey when scrubbed back, grey once the recording
// ended), the status panel's line in the same colour, and the timeline's button back to the edge.
// Drawing only. Render thread, between ImGui::NewFrame and ImGui::Render.
#pragma once

#include "live_edge.h"

namespace ts::viewer {

// The marker's badge centred across the top of the picture's middle, from `left` to `right`
// (ImGui's coordinates: between the status panel and the right column), over everything else;
// centred on the whole `width` when the middle is too narrow for it.
void DrawLiveBadge(const LiveMarker& marker, float left, float right, float width, float ui_scale);

// The marker's text as a wrapped line of the current panel, in the badge's colour.
void LiveStatusLine(const LiveMarker& marker);

// The timeline's "live" button: true when clicked (go live). While riding it reads "LIVE" and does
// nothing; after the recording ended it is not drawn.
bool LiveButton(const LiveMarker& marker);

}  // namespace ts::viewer
