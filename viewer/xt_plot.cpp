#include "xt_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ts::viewer {
namespace {

constexpr float kBarWidth = 14, kGap = 12, kPad = 6;
constexpr float kCurveWidth = 2, kMarkWidth = 1.5f;

// Where `value` falls among increasing `at`: the index before it and the weight of the one after.
struct Bracket {
  std::size_t i = 0;
  float w = 0;
};
Bracket BracketOf(const std::vector<double>& at, double value) {
  if (at.size() < 2 || value <= at.front()) return {0, 0};
  if (value >= at.back()) return {at.size() - 1, 0};
  const auto after = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), value) - at.begin());
  const double span = at[after] - at[after - 1];
  return {after - 1, static_cast<float>(span > 0 ? (value - at[after - 1]) / span : 0)};
}

// The field at (x bracket, t bracket): bilinear where the four values around are known, else the
// nearest of them (NaN when that is unknown too).
float Sample(const client::FrontResult& f, const Bracket& x, const Bracket& t) {
  const std::size_t nx = f.x_m.size(), nt = f.times_s.size();
  auto at = [&](std::size_t i, std::size_t k) { return f.values[std::min(k, nt - 1) * nx + std::min(i, nx - 1)]; };
  const float a = at(x.i, t.i), b = at(x.i + 1, t.i), c = at(x.i, t.i + 1), d = at(x.i + 1, t.i + 1);
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d)) {
    const float lower = a + (b - a) * x.w, upper = c + (d - c) * x.w;
    return lower + (upper - lower) * t.w;
  }
  const bool right = x.w >= 0.5f, later = t.w >= 0.5f;
  return at(x.i + (right ? 1 : 0), t.i + (later ? 1 : 0));
}

std::pair<double, double> Range(const std::vector<double>& v) {
  if (v.empty()) return {0, 1};
  const double lo = v.front(), hi = v.back();
  return {lo, hi > lo ? hi : lo + 1};
}

std::string SpeedText(const std::optional<double>& speed) {
  return speed ? fmt::format(" {:.2f} m/s", *speed) : std::string();
}

void OutlinedPolyline(render::PlotCanvas& canvas, const std::vector<glm::vec2>& points, render::Rgba colour,
                      float width) {
  if (points.size() == 1) {
    OutlinedLine(canvas, points[0], points[0], colour, width + 1);
    return;
  }
  canvas.Polyline(points, plot_colours::kOutline, width + 2);
  canvas.Polyline(points, colour, width);
}

void DrawField(render::PlotCanvas& canvas, const client::FrontResult& f, const PlotFrame& plot,
               const render::FieldScale& scale) {
  const int x0 = static_cast<int>(plot.box.x0), x1 = static_cast<int>(plot.box.x1);
  const int y0 = static_cast<int>(plot.box.y0), y1 = static_cast<int>(plot.box.y1);
  if (x1 <= x0 || y1 <= y0 || f.x_m.empty() || f.times_s.empty() ||
      f.values.size() != f.x_m.size() * f.times_s.size()) {
    canvas.FillRect(plot.box.x0, plot.box.y0, plot.box.x1, plot.box.y1, xt_colours::kMissing);
    return;
  }
  std::vector<Bracket> columns;
  for (int i = x0; i < x1; ++i) columns.push_back(BracketOf(f.x_m, plot.UAt(i + 0.5f)));
  render::Image field;
  field.width = x1 - x0;
  field.height = y1 - y0;
  field.rgba.resize(static_cast<std::size_t>(field.width) * static_cast<std::size_t>(field.height) * 4);
  std::size_t p = 0;
  for (int j = y0; j < y1; ++j) {
    const Bracket row = BracketOf(f.times_s, plot.VAt(j + 0.5f));
    for (const Bracket& column : columns) {
      const float v = Sample(f, column, row);
      const render::Rgba c =
          std::isfinite(v)
              ? render::ToRgba(render::MapColour(scale.scale, render::NormaliseToRange(v, scale.lo, scale.hi)))
              : xt_colours::kMissing;
      field.rgba[p] = c.r, field.rgba[p + 1] = c.g, field.rgba[p + 2] = c.b, field.rgba[p + 3] = 255;
      p += 4;
    }
  }
  canvas.Blit(field, x0, y0);
}

// The bar from lo (bottom) to hi (top) with round ticks, the unit over it and the level marked.
void DrawBar(render::PlotCanvas& canvas, const render::BitmapFont& font, const PlotBox& bar,
             const render::FieldScale& scale, double level) {
  using namespace plot_colours;
  const float h = bar.y1 - bar.y0;
  for (int j = static_cast<int>(bar.y0); j < static_cast<int>(bar.y1); ++j) {
    const float t = h > 0 ? (bar.y1 - (j + 0.5f)) / h : 0;
    canvas.FillRect(bar.x0, static_cast<float>(j), bar.x1, static_cast<float>(j + 1),
                    render::ToRgba(render::MapColour(scale.scale, scale.lo <= scale.hi ? t : 1 - t)));
  }
  canvas.StrokeRect(bar.x0 - 1, bar.y0 - 1, bar.x1 + 1, bar.y1 + 1, kAxis);
  const float lo = std::min(scale.lo, scale.hi), hi = std::max(scale.lo, scale.hi);
  auto y_of = [&](double v) { return bar.y1 - static_cast<float>((v - lo) / (hi - lo)) * h; };
  const int max_ticks = std::max(2, static_cast<int>(h / 40) + 1);
  for (float v : render::NiceTicks(lo, hi, max_ticks)) {
    const float y = std::round(y_of(v));
    canvas.FillRect(bar.x1 + 1, y, bar.x1 + 5, y + 1, kAxis);
    canvas.Text(font, {bar.x1 + 7, std::clamp(y - 0.5f * font.line_height, 0.0f, canvas.height() - font.line_height)},
                fmt::format("{:g}", static_cast<double>(v)), kText);
  }
  canvas.Text(font, {bar.x0, bar.y0 - 2 - font.line_height}, scale.unit, kText);
  if (level >= lo && level <= hi) {
    const float y = y_of(level);
    canvas.Line({bar.x0 - 3, y}, {bar.x1 + 3, y}, kOutline, 3);
    canvas.Line({bar.x0 - 3, y}, {bar.x1 + 3, y}, {255, 255, 255, 255}, 1);
  }
}

// Under the x axis' name: what each line is, with the fronts' speeds; wrapped to the picture.
struct LegendEntry {
  render::Rgba colour;
  std::string text;
  bool dashed = false;
  glm::vec2 at{0};  // the sample line's left end, at the text's top
};
constexpr float kLegendSample = 16, kLegendSpacing = 14;

std::vector<LegendEntry> LegendEntries(const client::FrontResult& f, const render::BitmapFont& font, float x0, float y0,
                                       float width) {
  std::vector<LegendEntry> entries = {
      {xt_colours::kUpstream, "back-layering (upstream)" + SpeedText(f.upstream_speed_m_s)},
      {xt_colours::kDownstream, "downstream" + SpeedText(f.downstream_speed_m_s)},
      {xt_colours::kFire, "fire", true},
      {plot_colours::kPlayhead, "now"},
      {xt_colours::kCamera, "camera", true},
  };
  glm::vec2 pen(x0, y0);
  for (LegendEntry& e : entries) {
    const float w = kLegendSample + 4 + render::PlotCanvas::TextWidth(font, e.text);
    if (pen.x > x0 && pen.x + w > width - kPad) pen = {x0, pen.y + font.line_height + 2};
    e.at = pen;
    pen.x += w + kLegendSpacing;
  }
  return entries;
}

float LegendHeight(const client::FrontResult& f, const render::BitmapFont& font, float x0, float width) {
  const std::vector<LegendEntry> entries = LegendEntries(f, font, x0, 0, width);
  return entries.back().at.y + font.line_height;
}

void DrawLegend(render::PlotCanvas& canvas, const render::BitmapFont& font, const client::FrontResult& f, float x,
                float y) {
  for (const LegendEntry& e : LegendEntries(f, font, x, y, static_cast<float>(canvas.width()))) {
    const glm::vec2 a(e.at.x, e.at.y + 0.5f * font.line_height), b = a + glm::vec2(kLegendSample, 0);
    if (e.dashed) {
      DashedLine(canvas, a, b, e.colour, kCurveWidth);
    } else {
      OutlinedLine(canvas, a, b, e.colour, kCurveWidth);
    }
    canvas.Text(font, {e.at.x + kLegendSample + 4, e.at.y}, e.text, plot_colours::kText);
  }
}

// A label on a dark box, readable on any colour of the field.
void BoxedText(render::PlotCanvas& canvas, const render::BitmapFont& font, glm::vec2 at, const std::string& text,
               render::Rgba colour) {
  const float w = render::PlotCanvas::TextWidth(font, text);
  canvas.FillRect(at.x - 2, at.y - 1, at.x + w + 2, at.y + font.line_height + 1, {0, 0, 0, 170});
  canvas.Text(font, at, text, colour);
}

}  // namespace

std::string DisplayUnit(const std::string& unit) { return unit == "C" ? "°C" : unit; }

std::string XtTitle(const client::FrontResult& front) {
  const std::string unit = DisplayUnit(front.unit);
  return fmt::format("{} {:g}{}{} front", front.field, front.level, unit.empty() ? "" : " ", unit);
}

render::FieldScale XtFieldScale(const client::FrontResult& front,
                                const std::optional<std::pair<double, double>>& temperature_range) {
  render::FieldScale scale;
  if (render::DefaultFieldScale(front.field, &scale)) {
    if (front.field == "temperature" && temperature_range && temperature_range->second > temperature_range->first) {
      scale.lo = static_cast<float>(temperature_range->first);
      scale.hi = static_cast<float>(temperature_range->second);
    }
    return scale;
  }
  scale = {render::ColourScale::kGas, DisplayUnit(front.unit), 0, 1};
  float hi = -INFINITY;
  for (float v : front.values) {
    if (std::isfinite(v)) hi = std::max(hi, v);
  }
  scale.hi = std::isfinite(hi) && hi > 0 ? std::max(hi, static_cast<float>(front.level)) : 1;
  return scale;
}

std::optional<std::pair<double, double>> TemperatureDisplayRange(const client::ExperimentMetadata& metadata) {
  const auto range = metadata.ranges.find("temperature_c");
  if (range == metadata.ranges.end() || !(range->second.second > range->second.first)) return std::nullopt;
  return range->second;
}

XtLayout LayoutXtPanel(const client::FrontResult& front, int width, int height, const render::BitmapFont& font) {
  XtLayout layout;
  layout.width = width;
  layout.height = height;
  const float line = font.line_height;
  const auto [x_lo, x_hi] = Range(front.x_m);
  const auto [t_lo, t_hi] = Range(front.times_s);
  // The legend's rows depend on the left margin, which depends on the box's height: a first guess
  // of one row is enough for the tick labels (their width barely changes with the height).
  const float top = 2 * line + 12;
  const float rough_h = std::max(1.0f, height - top - 3 * line - 18);
  const float left = std::max(VTickLabelWidth(font, t_lo, t_hi, rough_h) + 14,
                              0.5f * render::PlotCanvas::TextWidth(font, "t, s") + kPad);
  const float bottom = 2 * line + 18 + LegendHeight(front, font, std::round(left), static_cast<float>(width));
  const float box_h = std::max(1.0f, height - top - bottom);
  const float bar_labels = render::PlotCanvas::TextWidth(font, "-0000");
  const float right = kGap + kBarWidth + 7 + bar_labels + kPad;
  layout.plot.box = {std::round(left), std::round(top), std::round(std::max(left + 1, width - right)),
                     std::round(top + box_h)};
  layout.plot.u_lo = x_lo, layout.plot.u_hi = x_hi, layout.plot.v_lo = t_lo, layout.plot.v_hi = t_hi;
  const float bar_x = layout.plot.box.x1 + kGap;
  layout.bar = {bar_x, layout.plot.box.y0, bar_x + kBarWidth, layout.plot.box.y1};
  return layout;
}

std::vector<std::vector<glm::vec2>> FrontCurves(const client::FrontResult& front, const PlotFrame& plot,
                                                bool upstream) {
  std::vector<std::vector<glm::vec2>> curves;
  bool open = false;
  for (const client::FrontAtTime& at : front.fronts) {
    const std::optional<double>& x = upstream ? at.upstream_x_m : at.downstream_x_m;
    if (!x) {
      open = false;
      continue;
    }
    if (!open) curves.emplace_back();
    open = true;
    curves.back().push_back({plot.PixelX(*x), plot.PixelY(at.time_s)});
  }
  return curves;
}

render::Image DrawXtPanel(const client::FrontResult& front, const XtLayout& layout, const render::FieldScale& scale,
                          const render::BitmapFont& font) {
  using namespace plot_colours;
  render::PlotCanvas canvas(layout.width, layout.height, kBackground);
  const PlotBox& box = layout.plot.box;
  DrawField(canvas, front, layout.plot, scale);
  for (bool upstream : {true, false}) {
    for (const auto& curve : FrontCurves(front, layout.plot, upstream)) {
      OutlinedPolyline(canvas, curve, upstream ? xt_colours::kUpstream : xt_colours::kDownstream, kCurveWidth);
    }
  }
  if (front.fire_x_m >= layout.plot.u_lo && front.fire_x_m <= layout.plot.u_hi) {
    const float x = layout.plot.PixelX(front.fire_x_m);
    DashedLine(canvas, {x, box.y0}, {x, box.y1}, xt_colours::kFire, kCurveWidth);
    BoxedText(canvas, font, {x + 5, box.y0 + 3}, "fire", xt_colours::kFire);
  }
  DrawAxes(canvas, font, layout.plot, "x, m", "t, s");
  const std::string title = XtTitle(front);
  const std::string line =
      fmt::format("{}   (line y {:.1f} m, z {:.1f} m; downstream {})", title, front.y_m, front.z_m, front.downstream);
  canvas.Text(font, {0.5f * (box.x0 + box.x1 - render::PlotCanvas::TextWidth(font, line)), 4}, line, kText);
  DrawBar(canvas, font, layout.bar, scale, front.level);
  DrawLegend(canvas, font, front, box.x0, box.y1 + 2 * font.line_height + 14);
  return canvas.Take();
}

render::Image MarkXtPanel(render::Image base, const XtLayout& layout, const XtMarks& marks) {
  render::PlotCanvas canvas(std::move(base));
  const PlotBox& box = layout.plot.box;
  if (marks.camera_x_m && *marks.camera_x_m >= layout.plot.u_lo && *marks.camera_x_m <= layout.plot.u_hi) {
    const float x = layout.plot.PixelX(*marks.camera_x_m);
    DashedLine(canvas, {x, box.y0}, {x, box.y1}, xt_colours::kCamera, kMarkWidth);
  }
  if (marks.time_s && *marks.time_s >= layout.plot.v_lo && *marks.time_s <= layout.plot.v_hi) {
    const float y = layout.plot.PixelY(*marks.time_s);
    OutlinedLine(canvas, {box.x0, y}, {box.x1, y}, plot_colours::kPlayhead, kMarkWidth);
  }
  return canvas.Take();
}

std::optional<XtPick> PickXt(const XtLayout& layout, glm::vec2 at) {
  if (!layout.plot.box.Contains(at)) return std::nullopt;
  return XtPick{layout.plot.UAt(at.x), layout.plot.VAt(at.y)};
}

}  // namespace ts::viewer
