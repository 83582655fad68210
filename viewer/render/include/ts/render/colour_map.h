// The seed's colour scales for cross-sections (seed sections 4.2 and 5.3.8) as pure functions, and
// the colour bar that goes with each: what the viewer draws next to a cross-section, as data (the
// app draws the swatches and the text with ImGui). cross_section.frag mirrors MapColour exactly;
// the render tests hold the two together.
//
// Scales (t is the value normalised to the display range, clamped to [0, 1]):
//   kTemperature     HSV hue 240 -> 0 (blue, cold .. red, hot), S = V = 1
//   kOpticalDensity  grey, white (clear) -> black (dense smoke)
//   kGas             HSV hue 120 -> 0 (green, safe .. red, dangerous), S = V = 1
//   kVisibility      HSV hue 0 -> 120 (red, short sight lines .. green, long)
// For O2 danger lies at the low end: give it a reversed display range (lo = 21, hi = 15) and the
// same kGas scale turns red as oxygen falls.
//
// Pure functions, thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace ts::render {

enum class ColourScale { kTemperature = 0, kOpticalDensity = 1, kGas = 2, kVisibility = 3 };

// RGB in [0, 1] of hue `hue_deg` (any real; taken modulo 360), saturation and value in [0, 1].
glm::vec3 HsvToRgb(float hue_deg, float saturation, float value);

// (value - lo) / (hi - lo) clamped to [0, 1]; lo > hi reverses the scale. 0 when lo == hi or the
// value is NaN.
float NormaliseToRange(float value, float lo, float hi);

// The colour of normalised value `t` (clamped to [0, 1]) on `scale`.
glm::vec3 MapColour(ColourScale scale, float t);

// The scale, display unit and a default display range of a wire field name ("temperature",
// "optical_density", "extinction", "visibility", "o2", "co", "co2"). False for an unknown name.
struct FieldScale {
  ColourScale scale = ColourScale::kTemperature;
  std::string unit;  // as printed on the colour bar: "°C", "1/m", "m", "%", "ppm"
  float lo = 0, hi = 1;
};
bool DefaultFieldScale(std::string_view field, FieldScale* out);

// A colour bar: `swatches` evenly from lo (index 0) to hi, and tick labels at round values.
struct ColourBarTick {
  float value = 0;
  float position = 0;  // 0 at lo .. 1 at hi, along the bar
  std::string label;   // e.g. "250"
};
struct ColourBar {
  std::string title;  // "temperature (°C)"
  std::string unit;
  float lo = 0, hi = 1;
  std::vector<glm::vec3> swatches;
  std::vector<ColourBarTick> ticks;
};

// Round tick values (1, 2 or 5 times a power of ten apart) inside [min(lo,hi), max(lo,hi)], at
// most about `max_ticks` of them, in increasing order. Empty when lo == hi or either is not finite.
std::vector<float> NiceTicks(float lo, float hi, int max_ticks);

// The bar of `field` on `scale` over [lo, hi] with `swatch_count` (>= 2) swatches.
ColourBar MakeColourBar(std::string_view field, const FieldScale& scale, int swatch_count = 32, int max_ticks = 6);

}  // namespace ts::render
