// The window's "viewpoints" Dear ImGui panel: the nine saved viewpoints (recall, save), and the
// tour being flown (add the current camera and time as a keyframe, write the tour file). Drawing
// only: what was clicked comes back as ViewpointActions (the keys ask for the same through the
// same struct). Call between ImGui::NewFrame and ImGui::Render, on the render thread.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "viewpoints.h"

namespace ts::viewer {

struct ViewpointActions {
  std::optional<int> save_slot, recall_slot;  // 1..9
  bool add_tour_key = false, write_tour = false;
};

// `a` with whatever `b` asks as well (b's slot wins when both name one).
ViewpointActions MergeActions(ViewpointActions a, const ViewpointActions& b);

ViewpointActions DrawViewpointPanel(const Viewpoints& viewpoints, std::size_t tour_keys, const std::string& note);

}  // namespace ts::viewer
