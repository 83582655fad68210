// The HUD's readouts as text (issue 14): the values the server gave at a clicked point, each with
// where it comes from and, in the uncertainty view, "± error"; the walk's dose with its band; the
// legend of the cross-section's hatching. And where a click's probe goes. Pure functions,
// thread-safe: the HUD draws the lines, the tests read them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/client/client.h"
#include "ts/render/cross_section.h"

namespace ts::viewer {

// The fields a click asks for (temperature, visibility, o2, co, co2), each followed by its
// "_error" estimate when `with_errors`.
std::vector<std::string> ClickProbeFields(bool with_errors);

// "measured", "interpolated", "derived (calibrated)", "derived (default constants)"; "" for "".
std::string SourceLabel(std::string_view source);

// One line per field of `probe` that is not an error estimate, e.g.
//   "CO 480 ppm ± 120 (measured)"      (with its "co_error" in `probe` and `with_errors`)
//   "temperature 312 °C (interpolated)"
// Values of the first point.
std::vector<std::string> ProbeLines(const client::ProbeResult& probe, bool with_errors);

// The walk's dose:
//   "walk FED 0.42 (0.31-0.58), governing gas, 12 waypoints"  (the band's low and high FED)
//   "  gas 0.40  CO2 0.01  heat 0.02"
//   "  FED 1.0 may be reached from t = 1234 s (expected 1300 s)" / "... (expected: not reached)"
//   "  FED 1.0 not reached, even with the error estimates against"
// Without a band, the first two lines without the parenthesis and the third as expected only.
struct DoseView {
  std::size_t waypoints = 0;
  client::DoseTotals totals;
  std::optional<client::DoseCrossing> fed_1;
  std::optional<client::DoseBand> band;
};
std::vector<std::string> DoseLines(const DoseView& dose);

// "hatched: estimated error > 200 ppm; grey: > 600 ppm"; "" without hatching.
std::string HatchLegend(const render::CrossSectionSpec& spec);

// A cross-section's plane as a click sees it.
struct SectionPlane {
  int axis = 2;  // 0 x, 1 y, 2 z
  double position_m = 0;
};

// Where a click's probe goes: where the ray from `from` along `direction` (non-zero) crosses
// `plane`, when it does so in front of `from` and before `end` (where the sight line ended); else
// 5 cm short of `end` towards `from` (inside the tunnel, as the server requires).
std::array<double, 3> ClickProbePoint(const std::array<double, 3>& from, const std::array<double, 3>& direction,
                                      const std::array<double, 3>& end, const std::optional<SectionPlane>& plane);

}  // namespace ts::viewer
