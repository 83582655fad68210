#include "xt_place.h"

#include <algorithm>

namespace ts::viewer {
namespace {

// Unscaled pixels: the history a small plot, the x–t panel most of the middle's lower part (the
// scene keeps the upper part).
constexpr float kHistoryH = 250, kFrontMaxH = 460;
constexpr float kFrontShare = 0.62f;

}  // namespace

AnalysisBoxes PlaceAnalysisPanels(const PanelLayout& layout, bool front_open, bool history_open, float ui_scale) {
  const float s = ui_scale > 0 ? ui_scale : 1.0f;
  const float g = layout.gap;
  const float x0 = layout.status.x + layout.status.w + g, x1 = layout.right.x - g;
  const float bottom = layout.timeline.y - g, top = layout.status.y;
  AnalysisBoxes out;
  if (x1 <= x0 || bottom <= top) return out;
  const float w = x1 - x0, room = bottom - top;
  float y = bottom;
  if (history_open) {
    const float h = std::min(kHistoryH * s, (front_open ? 0.4f : 0.6f) * room);
    out.history = {x0, y - h, w, h};
    y -= h + g;
  }
  if (front_open) {
    const float h = std::min(kFrontMaxH * s, std::max(0.0f, std::min(y - top, kFrontShare * room)));
    out.front = {x0, y - h, w, h};
  }
  return out;
}

AnalysisBoxes PlaceOffscreenAnalysis(int width, int height, bool front, bool history, float ui_scale,
                                     bool window_panels) {
  const float s = ui_scale > 0 ? ui_scale : 1.0f;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  if (window_panels) return PlaceAnalysisPanels(LayoutPanels(w, h, s), front, history, s);
  const float g = 8 * s;
  AnalysisBoxes out;
  float bottom = h - g;
  if (front) {
    const float fh = std::min(kFrontMaxH * s, 0.45f * h);
    out.front = {g, bottom - fh, std::max(0.0f, w - 2 * g), fh};
    bottom = out.front.y - g;
  }
  if (history) {
    const float hw = std::min(440 * s, 0.45f * w), hh = std::min(kHistoryH * s, 0.35f * h);
    out.history = {w - g - hw, std::max(0.0f, bottom - hh), hw, hh};
  }
  return out;
}

render::Camera CameraMovedToX(const render::Camera& camera, double x_m) {
  glm::vec3 eye = camera.position();
  eye.x = static_cast<float>(x_m);
  render::Camera moved = render::Camera::LookingAt(eye, eye + camera.Forward());
  moved.set_clip(camera.near_m(), camera.far_m());
  return moved;
}

}  // namespace ts::viewer
