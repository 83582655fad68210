// Where the analysis panels go in the window (issue 18): the middle column between the status
// panel and the right-hand column, above the timeline, so that they cover neither those panels
// nor each other: the x–t panel over the point's history when both are open. And where a click in
// the x–t panel puts the camera. Pure, thread-safe.
#pragma once

#include "panel_layout.h"
#include "ts/render/camera.h"

namespace ts::viewer {

struct AnalysisBoxes {
  PanelBox front;    // h = 0 when closed
  PanelBox history;  // h = 0 when closed
};

AnalysisBoxes PlaceAnalysisPanels(const PanelLayout& layout, bool front_open, bool history_open, float ui_scale);

// In an offscreen frame of `width` x `height` without the window's panels: the x–t panel along the
// bottom, the history in the bottom right corner (above the x–t panel when both are drawn). With
// `window_panels` (--panels) as in the window.
AnalysisBoxes PlaceOffscreenAnalysis(int width, int height, bool front, bool history, float ui_scale,
                                     bool window_panels);

// `camera` moved along the tunnel to `x_m`, its height, side, view direction and clip planes kept.
render::Camera CameraMovedToX(const render::Camera& camera, double x_m);

}  // namespace ts::viewer
