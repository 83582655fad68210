#include "panel_layout.h"

#include <algorithm>

namespace ts::viewer {
namespace {

// Heights and widths in unscaled pixels (Dear ImGui's default 13 px font): the timeline's title
// bar, a row of buttons and the seek slider; the columns as wide as their longest usual line, but
// never more than about a third of the window each so that the picture keeps its middle.
constexpr float kGap = 8, kTimelineH = 84;
constexpr float kColumnMinW = 240, kColumnMaxW = 470, kColumnShare = 0.3f, kColumnMaxShare = 0.35f;

float ColumnWidth(float width, float s) {
  const float wanted = std::clamp(kColumnShare * width, kColumnMinW * s, kColumnMaxW * s);
  return std::min(wanted, kColumnMaxShare * width);
}

}  // namespace

PanelLayout LayoutPanels(float width, float height, float ui_scale) {
  const float s = ui_scale > 0 ? ui_scale : 1.0f;
  PanelLayout out;
  const float g = kGap * s;
  out.gap = g;
  const float timeline_h = std::min(kTimelineH * s, 0.4f * height);
  out.timeline = {g, height - g - timeline_h, width - 2 * g, timeline_h};
  const float column_h = std::max(0.0f, out.timeline.y - 2 * g);
  const float column_w = ColumnWidth(width, s);
  out.status = {g, g, column_w, column_h};
  out.right = {width - g - column_w, g, column_w, column_h};
  const float keys_x = out.status.x + out.status.w + g;
  out.keys = {keys_x, g, std::max(0.0f, width - g - keys_x), column_h};
  return out;
}

std::vector<PanelBox> StackPanels(const PanelBox& column, std::span<const float> heights, float gap, float min_h) {
  std::vector<PanelBox> boxes;
  boxes.reserve(heights.size());
  float y = column.y;
  const float bottom = column.y + column.h;
  for (float wanted : heights) {
    const float left = bottom - y;
    if (left < min_h) {
      boxes.push_back({column.x, y, column.w, 0});
      continue;
    }
    // A panel not drawn yet takes the rest; the next frame stacks it at its own height.
    boxes.push_back({column.x, y, column.w, left});
    y += (wanted > 0 ? std::min(wanted, left) : left) + gap;
  }
  return boxes;
}

bool Overlaps(const PanelBox& a, const PanelBox& b) {
  if (a.w <= 0 || a.h <= 0 || b.w <= 0 || b.h <= 0) return false;
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

bool Inside(const PanelBox& box, float width, float height) {
  return box.x >= 0 && box.y >= 0 && box.x + box.w <= width && box.y + box.h <= height;
}

}  // namespace ts::viewer
