#include "ts/render/smoke_optics.h"

#include <algorithm>
#include <cmath>

namespace ts::render {

float SliceOpacity(float extinction_per_m, float spacing_m) {
  if (!(extinction_per_m > 0.0f) || !(spacing_m > 0.0f)) return 0.0f;
  return 1.0f - std::exp(-extinction_per_m * spacing_m);
}

std::vector<float> PointExtinction(const TemperatureGrid& grid, const TunnelScene& scene, float spacing_m) {
  std::vector<float> k(grid.size(), 0.0f);
  auto known = [](float v) { return std::isfinite(v) && v > 0.0f ? v : 0.0f; };
  if (const auto* ext = grid.Field("extinction")) {
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = known((*ext)[i]);
  } else if (const auto* od = grid.Field("optical_density")) {
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = ExtinctionFromOpticalDensity(known((*od)[i]));
  } else if (grid.values_c.size() == k.size()) {
    // The opacity the temperature-only look gave a slice, turned back into K over the slab.
    const float span = std::max(scene.display_max_c - scene.display_min_c, 1.0f);
    const float slab = std::max(spacing_m, 1e-3f);
    for (std::size_t i = 0; i < k.size(); ++i) {
      const float t = grid.values_c[i];
      if (!std::isfinite(t)) continue;
      const float excess = std::clamp((t - scene.ambient_c) / span, 0.0f, 1.0f);
      const float opacity = std::min(0.85f * scene.smoke_opacity_scale * excess, 0.95f);
      k[i] = -std::log(1.0f - opacity) / slab;
    }
  }
  return k;
}

std::optional<MovingSlice> MovingSliceFor(std::span<const float> slice_x, float eye_x, float forward_x,
                                          float ahead_m) {
  if (slice_x.size() < 2 || eye_x < slice_x.front() || eye_x > slice_x.back()) return std::nullopt;
  const float spacing = slice_x[1] - slice_x[0];
  if (!(spacing > 0.0f)) return std::nullopt;
  const int below = std::clamp(static_cast<int>(std::floor((eye_x - slice_x.front()) / spacing)), 0,
                               static_cast<int>(slice_x.size()) - 2);
  MovingSlice moving;
  if (forward_x >= 0.0f) {
    // Walking towards +x: the slice at or behind the eye comes along in front of it.
    moving.slice = below;
    moving.weight = 1.0f - (eye_x - slice_x[below]) / spacing;
    moving.x_m = eye_x + ahead_m;
  } else {
    moving.slice = below + 1;
    moving.weight = 1.0f - (slice_x[below + 1] - eye_x) / spacing;
    moving.x_m = eye_x - ahead_m;
  }
  moving.weight = std::clamp(moving.weight, 0.0f, 1.0f);
  return moving;
}

}  // namespace ts::render
