// The split view's own overlay (Dear ImGui): over each half a label with its experiment's name
// and title and its time since ignition (and the experiment time), B's with how it is mapped
// (Froude time scale, time shift) and a note while A's time falls outside B's record; a line
// between the halves; and the difference section's panel (difference_panel.h) where it is shown.
// Drawing only. Render thread, between ImGui::NewFrame and ImGui::Render.
#pragma once

#include <optional>
#include <string>

#include "compare_clock.h"
#include "compare_layout.h"
#include "difference_worker.h"
#include "options.h"
#include "ts/client/client.h"

namespace ts::viewer {

struct CompareHudView {
  const client::ExperimentMetadata* a = nullptr;  // REQUIRES: set
  const client::ExperimentMetadata* b = nullptr;  // REQUIRES: set
  const CompareClock* clock = nullptr;            // REQUIRES: set
  const CompareOptions* compare = nullptr;        // REQUIRES: set
  double t_a_s = 0;                               // A's time shown
  SplitBoxes boxes;                               // in ImGui's (window) coordinates
  int width = 0, height = 0;                      // of the picture, ImGui's coordinates
  float ui_scale = 1;
  float label_top = 8;  // where the labels start from the top
  // The span of x the labels may use: between the window's left and right panel columns where
  // they are drawn (a label lies where its half and this span meet), else the whole width.
  float free_left = 0, free_right = 1e9f;
  std::string error;  // B's stream or follow error, "" for none
  // The difference section: shown when `difference_on`; its answer (nullopt: none yet) and where
  // its panel's bottom edge lies (above the timeline in the window).
  bool difference_on = false;
  std::optional<SectionOption> section;  // A's section (the difference needs one)
  std::optional<DifferenceAnswer> difference;
  float difference_bottom = 0;
  bool movable = false;  // the window: the difference panel may be moved and folded
};

void DrawCompareHud(const CompareHudView& view);

}  // namespace ts::viewer
