#include "scattered_sites.h"

#include <algorithm>

#include "interpolation_input.h"

namespace ts::core::internal {

Sites MergedSites(std::span<const PointSample> live, const Metric& metric, std::vector<std::size_t>* site_of) {
  struct Scaled {
    double x, y, z, value;
    std::size_t input;
  };
  std::vector<Scaled> points;
  points.reserve(live.size());
  for (std::size_t i = 0; i < live.size(); ++i) {
    const PointSample& s = live[i];
    points.push_back({s.position.x * metric.x_scale, s.position.y * metric.y_scale, s.position.z, s.value, i});
  }
  std::sort(points.begin(), points.end(), [](const Scaled& a, const Scaled& b) { return a.x < b.x; });
  if (site_of) site_of->assign(live.size(), 0);

  constexpr double kTol2 = kCoincidentM * kCoincidentM;
  std::vector<bool> taken(points.size(), false);
  Sites sites;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (taken[i]) continue;
    const Scaled& first = points[i];
    double sx = 0, sy = 0, sz = 0, sv = 0;
    int count = 0;
    // Sorted by x, so only the run of points within kCoincidentM along x can join this group.
    for (std::size_t j = i; j < points.size() && points[j].x - first.x < kCoincidentM; ++j) {
      if (taken[j]) continue;
      const double dx = points[j].x - first.x, dy = points[j].y - first.y, dz = points[j].z - first.z;
      if (dx * dx + dy * dy + dz * dz >= kTol2) continue;
      taken[j] = true;
      if (site_of) (*site_of)[points[j].input] = sites.size();
      sx += points[j].x;
      sy += points[j].y;
      sz += points[j].z;
      sv += points[j].value;
      ++count;
    }
    sites.x.push_back(sx / count);
    sites.y.push_back(sy / count);
    sites.z.push_back(sz / count);
    sites.value.push_back(sv / count);
  }
  return sites;
}

}  // namespace ts::core::internal
