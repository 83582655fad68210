// The smoke front's x–t panel as a picture (issue 18): the field along the line as an image (x
// across, time up) in the field's colour scale with its bar and unit, the upstream (back-layering)
// and downstream front curves on it, the fire's x, axes with ticks ("x, m", "t, s") and the level in
// the title ("temperature 50 °C front"); then, on a copy, the playhead (a horizontal line at the
// playback time) and the camera's x (a vertical line). A click on the picture maps back to (x, t).
// Every number comes from the server's FrontResult. Pure, thread-safe.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "ts/client/client.h"
#include "ts/render/colour_map.h"
#include "ts/render/plot_canvas.h"
#include "xt_axes.h"

namespace ts::viewer {

// The curves' colours: not on any of the field scales (hue 0..240 or grey), outlined in black.
namespace xt_colours {
inline constexpr render::Rgba kUpstream{255, 80, 255, 255};     // magenta: back-layering
inline constexpr render::Rgba kDownstream{255, 255, 255, 255};  // white
inline constexpr render::Rgba kFire{255, 140, 0, 255};
inline constexpr render::Rgba kCamera{120, 255, 255, 255};
inline constexpr render::Rgba kMissing{70, 70, 70, 255};  // no value at that x and time
}  // namespace xt_colours

// "°C" for the wire's "C"; other units as they are.
std::string DisplayUnit(const std::string& unit);
// "temperature 50 °C front", "visibility 10 m front", "fed 0.3 front".
std::string XtTitle(const client::FrontResult& front);

// The field's colour scale (colour_map.h) and unit; `temperature_range` (the experiment's display
// range, when it has one) for temperature. Unknown fields ("fed") get a grey-to-red gas scale over
// the values' own range.
render::FieldScale XtFieldScale(const client::FrontResult& front,
                                const std::optional<std::pair<double, double>>& temperature_range);

// The experiment's display range of temperature (its "temperature_c" range), when it has one.
std::optional<std::pair<double, double>> TemperatureDisplayRange(const client::ExperimentMetadata& metadata);

// Where everything goes in a `width` x `height` picture with text of `font`.
struct XtLayout {
  int width = 0, height = 0;
  PlotFrame plot;  // u: x (m), v: time (s)
  PlotBox bar;     // the colour bar, right of the plot
};
XtLayout LayoutXtPanel(const client::FrontResult& front, int width, int height, const render::BitmapFont& font);

// The picture without the playhead and camera marks.
render::Image DrawXtPanel(const client::FrontResult& front, const XtLayout& layout, const render::FieldScale& scale,
                          const render::BitmapFont& font);

// What moves while the panel is shown.
struct XtMarks {
  std::optional<double> time_s;      // the playhead
  std::optional<double> camera_x_m;  // the camera's x
};
// `base` (from DrawXtPanel) with the marks drawn on it, each clipped to the plot.
render::Image MarkXtPanel(render::Image base, const XtLayout& layout, const XtMarks& marks);

// The (x, t) under pixel `at` of the picture; nullopt outside the plot.
struct XtPick {
  double x_m = 0, time_s = 0;
};
std::optional<XtPick> PickXt(const XtLayout& layout, glm::vec2 at);

// The front's curves in pixels: one polyline per run of times at which that front exists.
std::vector<std::vector<glm::vec2>> FrontCurves(const client::FrontResult& front, const PlotFrame& plot, bool upstream);

}  // namespace ts::viewer
