// The difference section's look (issue 18): A − B on a diverging colour scale, blue (A colder,
// thinner, less: B more) through white (no difference) to red (A more), symmetric about 0 over
// ± a round limit at or above the largest difference; its bar's title and ticks; and the server's
// grid as a plane of rows and columns to draw. Pure, thread-safe.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::viewer {

// RGB in [0, 1] at `t` in [-1, 1] (clamped; NaN: mid grey): ColorBrewer RdBu's five stops,
// blue at -1, near-white at 0, red at +1.
glm::vec3 DivergingColour(float t);

// The scale's half range: the smallest of 1, 2, 2.5 or 5 x 10^k at or above `max_abs` (1 for 0 or
// less, or not finite).
double DifferenceLimit(double max_abs);

// The field's symbol and the unit as the bar prints them: "T" and "°C" for temperature ("C"
// becomes "°C"), "CO" and "ppm", "K" for extinction, "OD" for optical density, "S" for visibility,
// "O2", "CO2"; else the field's name and the unit as sent.
struct DifferenceLabel {
  std::string symbol, unit;
};
DifferenceLabel LabelOf(std::string_view field, std::string_view unit);

// Tick values from -limit to +limit, 0 among them: -limit, -limit/2, 0, +limit/2, +limit.
std::vector<double> DifferenceTicks(double limit);
// A tick's text: "+20", "0", "-2.5" (a sign on every non-zero one).
std::string TickText(double value);

// The server's difference grid as a plane: nu columns along its first free axis (x for y and z
// planes, else y), nv rows along its second (z, or y for a z plane), values[v * nu + u].
struct DifferencePlane {
  int nu = 0, nv = 0;
  char u_axis = 'y', v_axis = 'z';
  double u0_m = 0, du_m = 0, v0_m = 0, dv_m = 0;
  std::vector<float> values;
};
// kInvalidArgument for an axis other than 'x', 'y', 'z', a grid with more than one point along the
// plane's axis, or too few values.
Result<DifferencePlane> ToDifferencePlane(const client::DifferenceResult& result, char axis);

}  // namespace ts::viewer
