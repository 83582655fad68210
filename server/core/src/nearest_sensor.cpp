#include "nearest_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ts::core::internal {
namespace {

// The smallest and largest value of an axis over the grid's points and the sensors.
struct Span {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double Extent() const { return hi - lo; }
};

struct Candidate {
  double a2, z;  // squared distance in x and y, height
};

// The lower envelope of the parabolas a2 + (z - z_s)^2 of one row's candidates (Felzenszwalb and
// Huttenlocher's distance transform), so that the nearest candidate of every height on the row is
// found in one sweep: O(c log c + nz) instead of O(c * nz).
class LowerEnvelope {
 public:
  // REQUIRES: `row` non-empty. Reorders it.
  void Build(std::vector<Candidate>& row) {
    std::sort(row.begin(), row.end(), [](const Candidate& a, const Candidate& b) {
      return a.z != b.z ? a.z < b.z : a.a2 < b.a2;
    });
    parabolas_.clear();
    starts_.clear();
    for (std::size_t q = 0; q < row.size(); ++q) {
      const Candidate& c = row[q];
      if (!parabolas_.empty() && parabolas_.back().z == c.z) continue;  // a lower one at this height came first
      double s = -kInf;
      while (!parabolas_.empty()) {
        s = Crossing(parabolas_.back(), c);
        if (s > starts_.back()) break;
        parabolas_.pop_back();
        starts_.pop_back();
        s = -kInf;
      }
      parabolas_.push_back(c);
      starts_.push_back(s);
    }
  }

  // The distance (m) at heights z0 + k * dz, k < nz, into out[k].
  void Sweep(double z0, double dz, int nz, float* out) const {
    const std::size_t last = parabolas_.size() - 1;
    std::size_t at = dz >= 0 ? 0 : last;
    for (int k = 0; k < nz; ++k) {
      const double z = z0 + k * dz;
      if (dz >= 0) {
        while (at < last && starts_[at + 1] <= z) ++at;
      } else {
        while (at > 0 && starts_[at] > z) --at;
      }
      const Candidate& c = parabolas_[at];
      out[k] = static_cast<float>(std::sqrt(c.a2 + (z - c.z) * (z - c.z)));
    }
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Where b's parabola falls below a's, for a.z < b.z; written around the midpoint so that large
  // coordinates do not cancel.
  static double Crossing(const Candidate& a, const Candidate& b) {
    return 0.5 * (a.z + b.z) + (b.a2 - a.a2) / (2.0 * (b.z - a.z));
  }

  std::vector<Candidate> parabolas_;  // the envelope, by increasing z
  std::vector<double> starts_;        // parabolas_[m] is lowest from starts_[m] to starts_[m + 1]
};

}  // namespace

void NearestSensorDistances(std::span<const PointSample> live, const GridSpec& grid, std::span<float> out) {
  if (out.empty()) return;

  std::vector<Vec3> sensors;
  sensors.reserve(live.size());
  for (const PointSample& s : live) sensors.push_back(s.position);
  std::sort(sensors.begin(), sensors.end(), [](const Vec3& a, const Vec3& b) { return a.x < b.x; });
  std::vector<double> xs(sensors.size());
  for (std::size_t s = 0; s < sensors.size(); ++s) xs[s] = sensors[s].x;

  Span ys, zs;
  for (const Vec3& s : sensors) {
    ys.Add(s.y);
    zs.Add(s.z);
  }
  const Vec3 far = grid.Point(grid.nx - 1, grid.ny - 1, grid.nz - 1);
  ys.Add(grid.origin.y);
  ys.Add(far.y);
  zs.Add(grid.origin.z);
  zs.Add(far.z);
  const double yz2 = ys.Extent() * ys.Extent() + zs.Extent() * zs.Extent();
  const double z2 = zs.Extent() * zs.Extent();

  std::vector<Candidate> row;
  LowerEnvelope envelope;
  row.reserve(sensors.size());
  for (int i = 0; i < grid.nx; ++i) {
    const double x = grid.origin.x + i * grid.spacing.x;
    // Every point of this column has a sensor within dx_min^2 + yz2, so sensors farther than that
    // in x alone cannot be nearest for any of them.
    const auto at = std::lower_bound(xs.begin(), xs.end(), x);
    double dx_min = std::numeric_limits<double>::infinity();
    if (at != xs.end()) dx_min = *at - x;
    if (at != xs.begin()) dx_min = std::min(dx_min, x - *(at - 1));
    const double reach = std::sqrt(dx_min * dx_min + yz2);
    const auto first = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x - reach) - xs.begin());
    const auto last = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x + reach) - xs.begin());
    for (int j = 0; j < grid.ny; ++j) {
      const double y = grid.origin.y + j * grid.spacing.y;
      row.clear();
      double a2_min = std::numeric_limits<double>::infinity();
      for (std::size_t s = first; s < last; ++s) {
        const double dx = sensors[s].x - x, dy = sensors[s].y - y;
        row.push_back({dx * dx + dy * dy, sensors[s].z});
        a2_min = std::min(a2_min, row.back().a2);
      }
      // The same argument along the row: only sensors within a2_min + z2 in (x, y) can be nearest.
      const double keep = a2_min + z2;
      std::erase_if(row, [keep](const Candidate& c) { return c.a2 > keep; });
      envelope.Build(row);
      envelope.Sweep(grid.origin.z, grid.spacing.z, grid.nz, &out[grid.Index(i, j, 0)]);
    }
  }
}

}  // namespace ts::core::internal
