// A point's history as a small plot (issue 18): one field of a HistoryResult over time at the
// picked point, with its axes ("t, s" and the field with its unit), the point in the title and the
// playhead as a vertical line. Every number comes from the server's HistoryResult. Pure,
// thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "ts/client/client.h"
#include "ts/render/plot_canvas.h"
#include "xt_axes.h"

namespace ts::viewer {

inline constexpr render::Rgba kHistoryLine{255, 150, 60, 255};

// "temperature, °C"; "fed" alone when the field has no unit.
std::string HistoryValueLabel(const client::HistoryField& field);

// The plot's frame in a `width` x `height` picture: u time (s), v the field's value over the range
// of its known values (a flat history gets a range of 1 around it). `field` < result.fields.size().
PlotFrame LayoutHistoryPlot(const client::HistoryResult& result, std::size_t field, int width, int height,
                            const render::BitmapFont& font);

// The picture; `time_s` marks the playhead. A field without a known value says so in the plot.
render::Image DrawHistoryPlot(const client::HistoryResult& result, std::size_t field,
                              const std::array<double, 3>& point_m, std::optional<double> time_s, int width, int height,
                              const render::BitmapFont& font);

}  // namespace ts::viewer
