// The frame of the viewer's 2-D plots (the x–t panel, a point's history): a plot box inside a
// picture, the mapping between values and its pixels, and the axes drawn round it: ticks at round
// values with their labels, and each axis' name with its unit ("x, m", "t, s"). Pure (draws on a
// render::PlotCanvas), thread-safe.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "ts/render/plot_canvas.h"

namespace ts::viewer {

// A rectangle of a picture, pixels from its top left.
struct PlotBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Contains(glm::vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// The plot box and the ranges it shows: u across (left to right), v up (bottom to top).
struct PlotFrame {
  PlotBox box;
  double u_lo = 0, u_hi = 1, v_lo = 0, v_hi = 1;

  float PixelX(double u) const;
  float PixelY(double v) const;
  double UAt(float pixel_x) const;
  double VAt(float pixel_y) const;
};

// Colours of the plots, picked to be seen on the field's colour scales (hue 0..240, grey).
namespace plot_colours {
inline constexpr render::Rgba kBackground{28, 30, 36, 255};
inline constexpr render::Rgba kText{230, 230, 230, 255};
inline constexpr render::Rgba kAxis{170, 170, 170, 255};
inline constexpr render::Rgba kOutline{0, 0, 0, 255};
inline constexpr render::Rgba kPlayhead{255, 220, 60, 255};
}  // namespace plot_colours

// Axes along the box's left and bottom edges: ticks about every 80 px across and 30 px up, labelled
// with round values; `u_label` centred under the tick labels, `v_label` over the top left corner.
void DrawAxes(render::PlotCanvas& canvas, const render::BitmapFont& font, const PlotFrame& frame,
              const std::string& u_label, const std::string& v_label);

// The widest tick label DrawAxes writes on the v axis (to size the left margin).
float VTickLabelWidth(const render::BitmapFont& font, double v_lo, double v_hi, float box_height);

// A line outlined in black, so that it shows on any colour of the scales.
void OutlinedLine(render::PlotCanvas& canvas, glm::vec2 a, glm::vec2 b, render::Rgba colour, float width);
// A vertical or horizontal dashed outlined line from a to b.
void DashedLine(render::PlotCanvas& canvas, glm::vec2 a, glm::vec2 b, render::Rgba colour, float width);

}  // namespace ts::viewer
