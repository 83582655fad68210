#include "ts/render/colour_map.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ts::render {

glm::vec3 HsvToRgb(float hue_deg, float saturation, float value) {
  float h = std::fmod(hue_deg, 360.0f);
  if (h < 0) h += 360.0f;
  const float c = value * saturation;
  const float sector = h / 60.0f;
  const float x = c * (1.0f - std::abs(std::fmod(sector, 2.0f) - 1.0f));
  glm::vec3 rgb;
  switch (static_cast<int>(sector)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return rgb + glm::vec3(value - c);
}

float NormaliseToRange(float value, float lo, float hi) {
  if (!(std::isfinite(value)) || lo == hi) return 0.0f;
  return std::clamp((value - lo) / (hi - lo), 0.0f, 1.0f);
}

glm::vec3 MapColour(ColourScale scale, float t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 0.0f;
  switch (scale) {
    case ColourScale::kTemperature: return HsvToRgb(240.0f * (1.0f - t), 1, 1);
    case ColourScale::kOpticalDensity: return glm::vec3(1.0f - t);
    case ColourScale::kGas: return HsvToRgb(120.0f * (1.0f - t), 1, 1);
    case ColourScale::kVisibility: return HsvToRgb(120.0f * t, 1, 1);
  }
  return glm::vec3(0);
}

bool DefaultFieldScale(std::string_view field, FieldScale* out) {
  // Ranges where the experiment gives none: ambient to flame for temperature, the smoke levels that
  // matter for escape (visibility 0 .. 30 m), IDLH-like gas levels.
  if (field == "temperature") *out = {ColourScale::kTemperature, "°C", 0, 1000};
  else if (field == "optical_density") *out = {ColourScale::kOpticalDensity, "1/m", 0, 1};
  else if (field == "extinction") *out = {ColourScale::kOpticalDensity, "1/m", 0, 2.3f};
  else if (field == "visibility") *out = {ColourScale::kVisibility, "m", 0, 30};
  else if (field == "o2") *out = {ColourScale::kGas, "%", 21, 12};
  else if (field == "co") *out = {ColourScale::kGas, "ppm", 0, 2000};
  else if (field == "co2") *out = {ColourScale::kGas, "%", 0, 6};
  else return false;
  return true;
}

std::vector<float> NiceTicks(float lo, float hi, int max_ticks) {
  std::vector<float> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo == hi || max_ticks < 2) return ticks;
  const double a = std::min(lo, hi), b = std::max(lo, hi);
  const double raw = (b - a) / (max_ticks - 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power * 10;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  // Half a thousandth of a step of slack, so that a range ending on a tick keeps it.
  for (double v = std::ceil(a / step - 1e-3) * step; v <= b + 1e-3 * step; v += step) {
    ticks.push_back(static_cast<float>(std::abs(v) < 1e-9 * step ? 0.0 : v));
  }
  return ticks;
}

ColourBar MakeColourBar(std::string_view field, const FieldScale& scale, int swatch_count, int max_ticks) {
  ColourBar bar;
  bar.title = std::string(field) + " (" + scale.unit + ")";
  bar.unit = scale.unit;
  bar.lo = scale.lo;
  bar.hi = scale.hi;
  swatch_count = std::max(swatch_count, 2);
  for (int i = 0; i < swatch_count; ++i) {
    bar.swatches.push_back(MapColour(scale.scale, static_cast<float>(i) / static_cast<float>(swatch_count - 1)));
  }
  for (float v : NiceTicks(scale.lo, scale.hi, max_ticks)) {
    bar.ticks.push_back({v, NormaliseToRange(v, scale.lo, scale.hi), fmt::format("{:g}", static_cast<double>(v))});
  }
  return bar;
}

}  // namespace ts::render
