#include "error_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nearest_sensor.h"

namespace ts::core::internal {
namespace {

double Distance2(const Vec3& a, const Vec3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

constexpr double kCoincidentM = 1e-3;
constexpr double kStationM = 1e-3;

}  // namespace

double LeaveOneOutRate(std::span<const PointSample> live, const LeftOutPredictor& predict, double fallback_length_m) {
  double largest = 0;
  for (const auto& s : live) largest = std::max(largest, std::abs(s.value));
  const double fallback = largest / std::max(fallback_length_m, 1e-6);
  const std::size_t n = live.size();
  if (n < 3) return fallback;
  // Stations: sensors sharing an x within 1 mm, in order along the tunnel.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return live[a].position.x < live[b].position.x; });
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i : order) {
    if (groups.empty() || live[i].position.x - live[groups.back().front()].position.x > kStationM) groups.emplace_back();
    groups.back().push_back(i);
  }
  if (groups.size() < 3) {  // one sensor at a time
    groups.clear();
    for (std::size_t i = 0; i < n; ++i) groups.push_back({i});
  }
  const std::size_t tries = std::min(groups.size(), kLeftOut);
  std::vector<bool> out_mask(n);
  std::vector<std::size_t> kept;
  double e2 = 0, d2 = 0;
  std::size_t used = 0;
  for (std::size_t k = 0; k < tries; ++k) {
    const std::vector<std::size_t>& left = groups[k * groups.size() / tries];
    std::fill(out_mask.begin(), out_mask.end(), false);
    for (std::size_t i : left) out_mask[i] = true;
    kept.clear();
    for (std::size_t j = 0; j < n; ++j)
      if (!out_mask[j]) kept.push_back(j);
    const std::vector<double> predicted = predict(left, kept);
    for (std::size_t m = 0; m < left.size() && m < predicted.size(); ++m) {
      const PointSample& s = live[left[m]];
      double nearest2 = std::numeric_limits<double>::infinity();
      for (std::size_t j : kept) nearest2 = std::min(nearest2, Distance2(s.position, live[j].position));
      if (!(nearest2 > kCoincidentM * kCoincidentM) || !std::isfinite(nearest2) || !std::isfinite(predicted[m])) continue;
      const double e = predicted[m] - s.value;
      e2 += e * e;
      d2 += nearest2;
      ++used;
    }
  }
  if (used < 2 || !(d2 > 0)) return fallback;
  return std::sqrt(e2 / d2);
}

double TemperatureErrorRate(InterpolationMethod method, std::span<const PointSample> live,
                            const InterpolationOptions& options, double fallback_length_m) {
  std::vector<PointSample> others;
  std::vector<Vec3> at;
  return LeaveOneOutRate(
      live,
      [&](std::span<const std::size_t> left_out, std::span<const std::size_t> kept) {
        others.clear();
        at.clear();
        for (std::size_t j : kept) others.push_back(live[j]);
        for (std::size_t i : left_out) at.push_back(live[i].position);
        auto v = InterpolateAt(method, others, at, options);
        return v.ok() ? std::move(v).value() : std::vector<double>(left_out.size(), std::nan(""));
      },
      fallback_length_m);
}

void NearestDistances(std::span<const PointSample> live, std::span<const Vec3> points, std::span<float> out) {
  for (std::size_t p = 0; p < points.size() && p < out.size(); ++p) {
    double d2 = std::numeric_limits<double>::infinity();
    for (const auto& s : live) d2 = std::min(d2, Distance2(points[p], s.position));
    out[p] = static_cast<float>(std::sqrt(d2));
  }
}

void NearestDistances(std::span<const PointSample> live, const GridSpec& grid, std::span<float> out) {
  if (live.empty()) {
    std::fill(out.begin(), out.end(), std::numeric_limits<float>::infinity());
    return;
  }
  NearestSensorDistances(live, grid, out);
}

}  // namespace ts::core::internal
