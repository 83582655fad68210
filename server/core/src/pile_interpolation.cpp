#include "ts/core/pile_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ts/core/temporal.h"

namespace ts::core {
namespace {

// Linear interpolation in a sorted table, clamped at both ends. REQUIRES: xs non-empty, sorted.
double InterpolateClamped(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
  const std::size_t lo = hi - 1;
  const double w = (x - xs[lo]) / (xs[hi] - xs[lo]);
  return ys[lo] + w * (ys[hi] - ys[lo]);
}

constexpr double kSameHeightM = 1e-3;

}  // namespace

std::vector<PointSample> SamplesAt(std::span<const Sensor> sensors, Quantity quantity, double t_s) {
  std::vector<PointSample> out;
  for (const Sensor& s : sensors) {
    if (s.quantity != quantity) continue;
    if (auto v = SampleAt(s.series, t_s)) out.push_back({s.position, *v});
  }
  return out;
}

PileInterpolator::PileInterpolator(std::span<const PointSample> samples, double x_tolerance_m) {
  std::vector<PointSample> live;
  for (const auto& s : samples)
    if (std::isfinite(s.value)) live.push_back(s);
  std::sort(live.begin(), live.end(), [](const PointSample& a, const PointSample& b) {
    return a.position.x != b.position.x ? a.position.x < b.position.x : a.position.z < b.position.z;
  });
  std::size_t i = 0;
  while (i < live.size()) {
    std::size_t j = i;
    while (j < live.size() && live[j].position.x - live[i].position.x < x_tolerance_m) ++j;
    std::vector<PointSample> members(live.begin() + static_cast<std::ptrdiff_t>(i),
                                     live.begin() + static_cast<std::ptrdiff_t>(j));
    std::sort(members.begin(), members.end(),
              [](const PointSample& a, const PointSample& b) { return a.position.z < b.position.z; });
    Pile pile;
    double x_sum = 0;
    for (const auto& m : members) x_sum += m.position.x;
    pile.x = x_sum / static_cast<double>(members.size());
    for (std::size_t a = 0; a < members.size();) {
      std::size_t b = a;
      double z_sum = 0, v_sum = 0;
      while (b < members.size() && members[b].position.z - members[a].position.z < kSameHeightM) {
        z_sum += members[b].position.z;
        v_sum += members[b].value;
        ++b;
      }
      const auto n = static_cast<double>(b - a);
      pile.z.push_back(z_sum / n);
      pile.values.push_back(v_sum / n);
      a = b;
    }
    piles_.push_back(std::move(pile));
    i = j;
  }
}

double PileInterpolator::Pile::ValueAt(double zq) const { return InterpolateClamped(z, values, zq); }

std::optional<double> PileInterpolator::At(const Vec3& p) const {
  if (piles_.empty()) return std::nullopt;
  if (p.x <= piles_.front().x) return piles_.front().ValueAt(p.z);
  if (p.x >= piles_.back().x) return piles_.back().ValueAt(p.z);
  const auto hi = static_cast<std::size_t>(
      std::upper_bound(piles_.begin(), piles_.end(), p.x, [](double x, const Pile& pl) { return x < pl.x; }) -
      piles_.begin());
  const Pile& a = piles_[hi - 1];
  const Pile& b = piles_[hi];
  const double w = (p.x - a.x) / (b.x - a.x);
  return a.ValueAt(p.z) + w * (b.ValueAt(p.z) - a.ValueAt(p.z));
}

ScalarField PileInterpolator::Evaluate(const GridSpec& grid) const {
  ScalarField field{grid, std::vector<float>(grid.size(), std::numeric_limits<float>::quiet_NaN())};
  if (piles_.empty()) return field;
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k)
        field.values[grid.Index(i, j, k)] = static_cast<float>(*At(grid.Point(i, j, k)));
  return field;
}

}  // namespace ts::core
