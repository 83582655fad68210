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

float FireFlicker(float time_s, float frequency_hz) {
  const float w = 6.2831853f * std::max(frequency_hz, 0.01f) * time_s;
  const float s = std::sin(w) + 0.7f * std::sin(1.77f * w + 1.3f) + 0.5f * std::sin(0.42f * w + 0.4f);
  return 0.85f + 0.15f * s / 2.2f;  // |s| <= 2.2
}

float PuffingFrequencyHz(const TunnelScene& scene) {
  const float area = scene.fire_size_m.x * scene.fire_size_m.y;
  if (!(area > 0.0f)) return 1.5f;
  const float diameter = std::sqrt(4.0f * area / 3.14159265f);
  return 1.5f / std::sqrt(diameter);
}

std::optional<double> HeatReleaseAt(std::span<const double> times_s, std::span<const float> kw, double time_s) {
  if (times_s.empty() || times_s.size() != kw.size()) return std::nullopt;
  // The known samples on either side of time_s.
  std::optional<std::size_t> before, after;
  const auto upper = static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), time_s) - times_s.begin());
  for (std::size_t i = upper; i-- > 0;)
    if (std::isfinite(kw[i])) { before = i; break; }
  for (std::size_t i = upper; i < times_s.size(); ++i)
    if (std::isfinite(kw[i])) { after = i; break; }
  if (!before && !after) return std::nullopt;
  if (before && after && times_s[*after] > times_s[*before]) {
    const double f = (time_s - times_s[*before]) / (times_s[*after] - times_s[*before]);
    return kw[*before] + f * (kw[*after] - kw[*before]);
  }
  return before ? kw[*before] : kw[*after];
}

std::optional<float> HeatReleasePeakKw(const TunnelScene& scene) {
  float peak = 0.0f;
  for (float v : scene.hrr_kw)
    if (std::isfinite(v)) peak = std::max(peak, v);
  if (!(peak > 0.0f)) return std::nullopt;
  return peak;
}

std::optional<float> HeatReleaseShare(const TunnelScene& scene, float peak_kw, double time_s) {
  const std::optional<double> kw = HeatReleaseAt(scene.hrr_times_s, scene.hrr_kw, time_s);
  if (!kw || !(peak_kw > 0.0f)) return std::nullopt;
  return static_cast<float>(std::clamp(*kw / peak_kw, 0.0, 1.0));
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
