#include "history_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "xt_plot.h"

namespace ts::viewer {
namespace {

constexpr float kLineWidth = 2;

// The first point's values of `field` (the panel asks for one point).
std::vector<float> Values(const client::HistoryResult& r, std::size_t field) {
  const auto& v = r.fields[field].values;
  const std::size_t n = std::min(v.size(), r.times_s.size());
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)};
}

}  // namespace

std::string HistoryValueLabel(const client::HistoryField& field) {
  const std::string unit = DisplayUnit(field.unit);
  return unit.empty() ? field.name : field.name + ", " + unit;
}

PlotFrame LayoutHistoryPlot(const client::HistoryResult& result, std::size_t field, int width, int height,
                            const render::BitmapFont& font) {
  PlotFrame frame;
  const std::vector<float> values = Values(result, field);
  float lo = INFINITY, hi = -INFINITY;
  for (float v : values) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) lo -= 0.5f, hi += 0.5f;
  // A little room above and below, so that the curve does not run along the frame.
  const float margin = 0.05f * (hi - lo);
  frame.v_lo = lo - margin, frame.v_hi = hi + margin;
  frame.u_lo = result.times_s.empty() ? 0 : result.times_s.front();
  frame.u_hi = result.times_s.empty() ? 1 : std::max(result.times_s.back(), frame.u_lo + 1);
  const float line = font.line_height;
  const float top = 2 * line + 12, bottom = 2 * line + 10;
  const float box_h = std::max(1.0f, height - top - bottom);
  const float left = VTickLabelWidth(font, frame.v_lo, frame.v_hi, box_h) + 14;
  frame.box = {std::round(left), std::round(top), std::round(std::max(left + 1, width - 12.0f)),
               std::round(top + box_h)};
  return frame;
}

render::Image DrawHistoryPlot(const client::HistoryResult& result, std::size_t field,
                              const std::array<double, 3>& point_m, std::optional<double> time_s, int width, int height,
                              const render::BitmapFont& font) {
  using namespace plot_colours;
  render::PlotCanvas canvas(width, height, kBackground);
  if (field >= result.fields.size()) return canvas.Take();
  const PlotFrame frame = LayoutHistoryPlot(result, field, width, height, font);
  const client::HistoryField& f = result.fields[field];
  const std::string title =
      fmt::format("{} at x {:.1f}, y {:.1f}, z {:.1f} m", f.name, point_m[0], point_m[1], point_m[2]);
  canvas.Text(font, {0.5f * (width - render::PlotCanvas::TextWidth(font, title)), 4}, title, kText);
  DrawAxes(canvas, font, frame, "t, s", HistoryValueLabel(f));
  // A missing value breaks the line.
  const std::vector<float> values = Values(result, field);
  std::vector<glm::vec2> run;
  bool any = false;
  auto flush = [&] {
    canvas.Polyline(run, kHistoryLine, kLineWidth);
    run.clear();
  };
  for (std::size_t t = 0; t < values.size(); ++t) {
    if (!std::isfinite(values[t])) {
      flush();
      continue;
    }
    any = true;
    run.push_back({frame.PixelX(result.times_s[t]), frame.PixelY(values[t])});
  }
  flush();
  if (!any) {
    const std::string none = "no known value at this point";
    canvas.Text(font,
                {0.5f * (frame.box.x0 + frame.box.x1 - render::PlotCanvas::TextWidth(font, none)),
                 0.5f * (frame.box.y0 + frame.box.y1 - font.line_height)},
                none, kText);
  }
  if (time_s && *time_s >= frame.u_lo && *time_s <= frame.u_hi) {
    const float x = frame.PixelX(*time_s);
    canvas.Line({x, frame.box.y0}, {x, frame.box.y1}, kPlayhead, 1.5f);
  }
  return canvas.Take();
}

}  // namespace ts::viewer
