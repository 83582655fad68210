#include "ts/render/lighting.h"

#include <algorithm>
#include <cmath>

namespace ts::render {

std::vector<float> LampIntensities(std::span<const glm::vec3> lamps, const TemperatureGrid& grid,
                                   std::span<const float> extinction) {
  std::vector<float> out(lamps.size(), 1.0f);
  if (extinction.size() != grid.size() || grid.size() == 0 || grid.nz < 2) return out;
  const int j = grid.ny / 2;  // across the middle of the tunnel
  for (std::size_t l = 0; l < lamps.size(); ++l) {
    const float fi = grid.spacing_m.x > 0 ? (lamps[l].x - grid.origin_m.x) / grid.spacing_m.x : 0.0f;
    const int i = std::clamp(static_cast<int>(std::lround(fi)), 0, grid.nx - 1);
    // Trapezoid rule down the column, only below the lamp.
    double optical_depth = 0;
    for (int k = 0; k + 1 < grid.nz; ++k) {
      const float z0 = grid.Point(i, j, k).z, z1 = grid.Point(i, j, k + 1).z;
      const float top = std::min(z1, lamps[l].z);
      if (top <= z0) continue;
      const float k0 = extinction[grid.Index(i, j, k)], k1 = extinction[grid.Index(i, j, k + 1)];
      optical_depth += 0.5 * (std::max(k0, 0.0f) + std::max(k1, 0.0f)) * (top - z0);
    }
    out[l] = static_cast<float>(std::exp(-optical_depth));
  }
  return out;
}

float FireFlicker(float time_s) {
  const float s = std::sin(7.3f * time_s) + 0.7f * std::sin(12.9f * time_s + 1.3f) + 0.5f * std::sin(3.1f * time_s + 0.4f);
  return 0.85f + 0.15f * s / 2.2f;  // |s| <= 2.2
}

int DownstreamSign(const TemperatureGrid& grid, std::span<const float> temperature_c, float fire_x, float ambient_c,
                   float reach_m) {
  if (temperature_c.size() != grid.size() || grid.size() == 0) return 0;
  double up = 0, down = 0;
  int n_up = 0, n_down = 0;
  for (int i = 0; i < grid.nx; ++i) {
    const float x = grid.Point(i, 0, 0).x;
    const float d = x - fire_x;
    if (std::abs(d) > reach_m || std::abs(d) < 0.5f * grid.spacing_m.x) continue;
    for (int j = 0; j < grid.ny; ++j) {
      for (int k = 0; k < grid.nz; ++k) {
        const float t = temperature_c[grid.Index(i, j, k)];
        if (!std::isfinite(t)) continue;
        const double excess = std::max(t - ambient_c, 0.0f);
        if (d > 0) down += excess, ++n_down;
        else up += excess, ++n_up;
      }
    }
  }
  const double mean_up = n_up ? up / n_up : 0, mean_down = n_down ? down / n_down : 0;
  if (std::max(mean_up, mean_down) < 2.0) return 0;
  if (std::abs(mean_down - mean_up) <= 0.1 * std::max(mean_up, mean_down)) return 0;
  return mean_down > mean_up ? 1 : -1;
}

}  // namespace ts::render
