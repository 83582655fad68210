#include "xt_axes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ts/render/colour_map.h"

namespace ts::viewer {
namespace {

constexpr float kTickLength = 4;
constexpr float kUTickSpacingPx = 80, kVTickSpacingPx = 30;

int TickCount(float extent_px, float spacing_px) { return std::max(2, static_cast<int>(extent_px / spacing_px) + 1); }

std::vector<float> Ticks(double lo, double hi, float extent_px, float spacing_px) {
  return render::NiceTicks(static_cast<float>(lo), static_cast<float>(hi), TickCount(extent_px, spacing_px));
}

std::string TickLabel(float value) { return fmt::format("{:g}", static_cast<double>(value)); }

}  // namespace

float PlotFrame::PixelX(double u) const {
  const double span = u_hi - u_lo;
  return box.x0 + static_cast<float>(span != 0 ? (u - u_lo) / span : 0) * (box.x1 - box.x0);
}

float PlotFrame::PixelY(double v) const {
  const double span = v_hi - v_lo;
  return box.y1 - static_cast<float>(span != 0 ? (v - v_lo) / span : 0) * (box.y1 - box.y0);
}

double PlotFrame::UAt(float pixel_x) const {
  const float w = box.x1 - box.x0;
  return u_lo + (w > 0 ? (pixel_x - box.x0) / w : 0) * (u_hi - u_lo);
}

double PlotFrame::VAt(float pixel_y) const {
  const float h = box.y1 - box.y0;
  return v_lo + (h > 0 ? (box.y1 - pixel_y) / h : 0) * (v_hi - v_lo);
}

float VTickLabelWidth(const render::BitmapFont& font, double v_lo, double v_hi, float box_height) {
  float widest = 0;
  for (float v : Ticks(v_lo, v_hi, box_height, kVTickSpacingPx)) {
    widest = std::max(widest, render::PlotCanvas::TextWidth(font, TickLabel(v)));
  }
  return widest;
}

void DrawAxes(render::PlotCanvas& canvas, const render::BitmapFont& font, const PlotFrame& frame,
              const std::string& u_label, const std::string& v_label) {
  using namespace plot_colours;
  const PlotBox& b = frame.box;
  canvas.StrokeRect(b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1, kAxis);
  const float line = font.line_height;
  for (float u : Ticks(frame.u_lo, frame.u_hi, b.x1 - b.x0, kUTickSpacingPx)) {
    const float x = std::round(frame.PixelX(u));
    canvas.FillRect(x, b.y1 + 1, x + 1, b.y1 + 1 + kTickLength, kAxis);
    const std::string label = TickLabel(u);
    const float w = render::PlotCanvas::TextWidth(font, label);
    canvas.Text(font, {std::clamp(x - 0.5f * w, 0.0f, static_cast<float>(canvas.width()) - w), b.y1 + 2 + kTickLength},
                label, kText);
  }
  for (float v : Ticks(frame.v_lo, frame.v_hi, b.y1 - b.y0, kVTickSpacingPx)) {
    const float y = std::round(frame.PixelY(v));
    canvas.FillRect(b.x0 - 1 - kTickLength, y, b.x0 - 1, y + 1, kAxis);
    const std::string label = TickLabel(v);
    const float w = render::PlotCanvas::TextWidth(font, label);
    canvas.Text(font, {b.x0 - 3 - kTickLength - w, std::clamp(y - 0.5f * line, 0.0f, canvas.height() - line)}, label,
                kText);
  }
  const float u_w = render::PlotCanvas::TextWidth(font, u_label);
  canvas.Text(font, {0.5f * (b.x0 + b.x1 - u_w), b.y1 + 2 + kTickLength + line}, u_label, kText);
  const float v_w = render::PlotCanvas::TextWidth(font, v_label);
  canvas.Text(font, {std::max(0.0f, b.x0 - 0.5f * v_w), b.y0 - 2 - line}, v_label, kText);
}

void OutlinedLine(render::PlotCanvas& canvas, glm::vec2 a, glm::vec2 b, render::Rgba colour, float width) {
  canvas.Line(a, b, plot_colours::kOutline, width + 2);
  canvas.Line(a, b, colour, width);
}

void DashedLine(render::PlotCanvas& canvas, glm::vec2 a, glm::vec2 b, render::Rgba colour, float width) {
  constexpr float kDash = 6, kGap = 4;
  const float length = glm::length(b - a);
  if (!(length > 0)) return;
  const glm::vec2 along = (b - a) / length;
  for (float s = 0; s < length; s += kDash + kGap) {
    OutlinedLine(canvas, a + along * s, a + along * std::min(length, s + kDash), colour, width);
  }
}

}  // namespace ts::viewer
