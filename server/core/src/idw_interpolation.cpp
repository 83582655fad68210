#include "ts/core/idw_interpolation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "interpolation_input.h"
#include "point_blocks.h"
#include "scattered_sites.h"
#include "site_sums.h"

namespace ts::core {
namespace internal {

// Outside the anonymous namespace: IdwInterpolator::State holds these, and a type with external
// linkage may not hold one with internal linkage.
struct IdwNeighbour {
  double d2;          // squared distance in the metric
  std::size_t site;
};

}  // namespace internal
namespace {

constexpr double kAtSite2 = internal::kAtSiteM * internal::kAtSiteM;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Neighbour = internal::IdwNeighbour;

// v = 1 / sqrt(v) for every element, two per instruction where SSE2 is (every x86-64 processor).
void InverseSquareRoots(std::vector<double>& v) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128d one = _mm_set1_pd(1.0);
  for (; i + 2 <= v.size(); i += 2)
    _mm_storeu_pd(&v[i], _mm_div_pd(one, _mm_sqrt_pd(_mm_loadu_pd(&v[i]))));
#endif
  for (; i < v.size(); ++i) v[i] = 1.0 / std::sqrt(v[i]);
}

}  // namespace

struct IdwInterpolator::State {
  internal::Sites sites;
  double lowest = 0, highest = 0;  // the range of the sites' values
  // Each site's nodal function, value + slope * (z - z_site) = intercept + slope * z; slope 0 and
  // intercept = value without vertical gradients.
  std::vector<double> intercept, slope;
  bool sloped = false;  // whether any slope is not 0

  internal::SiteArrays Arrays(const std::vector<double>& weight) const {
    return {sites.x.data(), sites.y.data(), sites.z.data(), weight.data(), sites.size()};
  }

  // The value of the site nearest to q (in the metric): the answer at a site, and the fallback when
  // weights cannot be formed.
  double NearestValue(double qx, double qy, double qz) const {
    double best = std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    for (std::size_t s = 0; s < sites.size(); ++s) {
      const double dx = sites.x[s] - qx, dy = sites.y[s] - qy, dz = sites.z[s] - qz;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best) {
        best = d2;
        at = s;
      }
    }
    return sites.value[at];
  }

  double Bounded(double v) const { return std::clamp(v, lowest, highest); }

  // Evaluates one block of query points (world coordinates) into values[0 .. kBlock).
  class BlockEvaluator {
   public:
    BlockEvaluator(const IdwOptions& options, const State& state)
        : options_(options), state_(state) {}

    void operator()(const internal::PointBlock& world, double* values) {
      internal::PointBlock q = world;
      for (double& x : q.x) x *= options_.x_scale;
      for (double& y : q.y) y *= options_.y_scale;
      if (options_.k_nearest > 0 || options_.radius_m > 0) {
        Local(q, values);
      } else {
        Global(q, values);
      }
    }

   private:
    // With every site: the sums of w and w * intercept, and of w * slope when sloped (a second pass
    // of the same vector kernel), so that the nodal mean is (sum w a + z sum w g) / sum w.
    void Global(const internal::PointBlock& q, double* values) {
      internal::InverseDistanceSums(state_.Arrays(state_.intercept), options_.power, q, sum_w_, sum_wv_, min_d2_);
      if (state_.sloped) {
        internal::InverseDistanceSums(state_.Arrays(state_.slope), options_.power, q, sum_w_, sum_wg_, min_d2_);
        for (int b = 0; b < q.count; ++b) sum_wv_[b] += q.z[b] * sum_wg_[b];
      }
      for (int b = 0; b < q.count; ++b) {
        const double v = sum_wv_[b] / sum_w_[b];
        // At a site, or where the weights under- or overflowed: the nearest site's value.
        values[b] = (min_d2_[b] < kAtSite2 || !(sum_w_[b] > 0) || !std::isfinite(v))
                        ? state_.NearestValue(q.x[b], q.y[b], q.z[b])
                        : state_.Bounded(v);
      }
    }

    // The k nearest (or those within the radius) of each point, among candidates chosen once per
    // block: a site whose least distance to the block's bounding box exceeds the k-th smallest
    // greatest distance cannot be among the k nearest of any point of the block. Balanced, each
    // side's k nearest are bounded the same way by the sites on that side of the whole block.
    void Local(const internal::PointBlock& q, double* values) {
      const internal::Sites& all = state_.sites;  // not `sites`: that names State's field (-Wshadow)
      const std::size_t n = all.size();
      std::array<double, 3> lo{q.x[0], q.y[0], q.z[0]}, hi = lo;
      for (int b = 1; b < q.count; ++b) {
        const std::array<double, 3> p{q.x[b], q.y[b], q.z[b]};
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
      }
      least_.resize(n);
      greatest_.resize(n);
      for (std::size_t s = 0; s < n; ++s) {
        const std::array<double, 3> p{all.x[s], all.y[s], all.z[s]};
        double least = 0, greatest = 0;
        for (int a = 0; a < 3; ++a) {
          const double below = lo[a] - p[a], above = p[a] - hi[a];
          const double gap = std::max({below, above, 0.0});
          const double far = std::max(std::abs(below), std::abs(above));
          least += gap * gap;
          greatest += far * far;
        }
        least_[s] = least;
        greatest_[s] = greatest;
      }
      const std::size_t k = options_.k_nearest > 0 ? std::min<std::size_t>(options_.k_nearest, n) : n;
      const double r2 = options_.radius_m > 0 ? options_.radius_m * options_.radius_m : kInf;
      double kth = kInf;
      if (options_.k_nearest > 0 && !options_.balance_along_x) {
        kth = KthGreatest(k, [](std::size_t) { return true; });
      } else if (options_.k_nearest > 0) {
        // Sites on one side of every point of the block. When both sides hold their share for
        // every point, each side's share bounds it; otherwise one side may take up to all k.
        const auto up = [&](std::size_t s) { return all.x[s] <= lo[0]; };
        const auto down = [&](std::size_t s) { return all.x[s] > hi[0]; };
        const std::size_t up_share = k / 2, down_share = k - k / 2;
        std::size_t ups = 0, downs = 0;
        for (std::size_t s = 0; s < n; ++s) {
          ups += up(s);
          downs += down(s);
        }
        const bool shares = ups >= up_share && downs >= down_share;
        kth = std::max(KthGreatest(shares ? up_share : k, up), KthGreatest(shares ? down_share : k, down));
      }
      // Every point's nearest site is within the smallest greatest distance: keep those too, for
      // the points with no site inside the radius.
      const double nearest_reach = *std::min_element(greatest_.begin(), greatest_.end());
      const double reach = std::max(std::min(kth, r2), nearest_reach);
      candidates_.clear();
      for (std::size_t s = 0; s < n; ++s)
        if (least_[s] <= reach) candidates_.push_back(s);

      const double exponent = -0.5 * options_.power;
      for (int b = 0; b < q.count; ++b) {
        near_.clear();
        Neighbour nearest{kInf, 0};
        for (std::size_t s : candidates_) {
          const double dx = all.x[s] - q.x[b], dy = all.y[s] - q.y[b], dz = all.z[s] - q.z[b];
          const Neighbour nb{dx * dx + dy * dy + dz * dz, s};
          if (nb.d2 < nearest.d2) nearest = nb;
          if (nb.d2 <= r2) near_.push_back(nb);
        }
        if (nearest.d2 < kAtSite2 || near_.empty()) {
          values[b] = all.value[nearest.site];
          continue;
        }
        const std::size_t used = options_.balance_along_x ? Balanced(k, q.x[b]) : Nearest(near_.begin(), near_.end(), k);
        // The nodal mean, kept within the range of the values it was made of.
        double sum_w = 0, sum_wv = 0, least = kInf, most = -kInf;
        // The weights first, in a loop of their own (power 1 is a square root and a division per
        // neighbour: most of the time per point, so two at a time).
        weight_.resize(used);
        for (std::size_t m = 0; m < used; ++m) weight_[m] = near_[m].d2;
        if (options_.power == 1.0) {
          InverseSquareRoots(weight_);
        } else if (options_.power == 2.0) {
          for (double& w : weight_) w = 1.0 / w;
        } else {
          for (double& w : weight_) w = std::pow(w, exponent);
        }
        for (std::size_t m = 0; m < used; ++m) {
          const double w = weight_[m];
          const std::size_t site = near_[m].site;
          sum_w += w;
          sum_wv += w * (all.value[site] + state_.slope[site] * (q.z[b] - all.z[site]));
          least = std::min(least, all.value[site]);
          most = std::max(most, all.value[site]);
        }
        const double v = sum_wv / sum_w;
        values[b] = (sum_w > 0 && std::isfinite(v)) ? std::clamp(v, least, most) : all.value[nearest.site];
      }
    }

    // The k-th smallest greatest distance among the sites `keep` accepts; infinity when fewer.
    template <typename Keep>
    double KthGreatest(std::size_t k, Keep keep) {
      order_.clear();
      for (std::size_t s = 0; s < greatest_.size(); ++s)
        if (keep(s)) order_.push_back(greatest_[s]);
      if (order_.size() < k) return kInf;
      std::nth_element(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(k - 1), order_.end());
      return order_[k - 1];
    }

    // Moves the k nearest of [first, last) to its front; returns how many there are (k or fewer).
    static std::size_t Nearest(std::vector<Neighbour>::iterator first, std::vector<Neighbour>::iterator last,
                               std::size_t k) {
      const auto n = static_cast<std::size_t>(last - first);
      if (n > k)
        std::nth_element(first, first + static_cast<std::ptrdiff_t>(k - 1), last,
                         [](const Neighbour& x, const Neighbour& y) { return x.d2 < y.d2; });
      return std::min(n, k);
    }

    // The k of near_ to use, moved to its front: up to half from each side of x (upstream sites at
    // or before it, downstream ones after), the nearest of each side, the other side making up
    // for one that has fewer. Returns how many.
    std::size_t Balanced(std::size_t k, double x) {
      const auto split = std::partition(near_.begin(), near_.end(),
                                        [&](const Neighbour& nb) { return state_.sites.x[nb.site] <= x; });
      const auto up = static_cast<std::size_t>(split - near_.begin()), down = near_.size() - up;
      std::size_t take_up = std::min(up, k / 2);
      const std::size_t take_down = std::min(down, k - take_up);
      take_up = std::min(up, k - take_down);
      Nearest(near_.begin(), split, take_up);
      Nearest(split, near_.end(), take_down);
      // Close the gap between the two chosen groups.
      if (take_up < up)
        std::copy(split, split + static_cast<std::ptrdiff_t>(take_down), near_.begin() + static_cast<std::ptrdiff_t>(take_up));
      return take_up + take_down;
    }

    const IdwOptions& options_;
    const State& state_;
    double sum_w_[internal::kBlock]{}, sum_wv_[internal::kBlock]{}, sum_wg_[internal::kBlock]{},
        min_d2_[internal::kBlock]{};
    // Scratch reused across blocks, so that a call allocates per site, not per point.
    std::vector<double> least_, greatest_, order_, weight_;
    std::vector<std::size_t> candidates_;
    std::vector<Neighbour> near_;
  };
};

namespace {

Status CheckOptions(const IdwOptions& o) {
  if (!(o.power > 0 && o.power <= 16)) return Status::InvalidArgument("idw power must lie in (0, 16]");
  if (o.k_nearest < 0) return Status::InvalidArgument("idw k_nearest must be >= 0");
  if (!(o.radius_m >= 0 && std::isfinite(o.radius_m))) return Status::InvalidArgument("idw radius_m must be >= 0");
  if (o.gradient_neighbours < 1) return Status::InvalidArgument("idw gradient_neighbours must be >= 1");
  TS_RETURN_IF_ERROR(internal::CheckXScale(o.x_scale));
  return internal::CheckYScale(o.y_scale);
}

// Each site's vertical slope dv/dz: the weighted least-squares slope through the site over its
// `neighbours` nearest sites in the metric, weights 1 / d^2. A neighbourhood without height spread
// (its weighted mean square of dz below 1 mm^2, e.g. a row of sensors at one height) gives 0.
// O(n^2) for n sites.
std::vector<double> VerticalSlopes(const internal::Sites& s, std::size_t neighbours) {
  const std::size_t n = s.size();
  std::vector<double> slope(n, 0.0);
  if (n < 2) return slope;
  const std::size_t m = std::min(neighbours, n - 1);
  std::vector<Neighbour> others(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t at = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
      others[at++] = {dx * dx + dy * dy + dz * dz, j};
    }
    std::nth_element(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(m - 1), others.end(),
                     [](const Neighbour& a, const Neighbour& b) { return a.d2 < b.d2; });
    double sw = 0, szz = 0, szv = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t j = others[k].site;
      const double w = 1.0 / others[k].d2, dz = s.z[j] - s.z[i];
      sw += w;
      szz += w * dz * dz;
      szv += w * dz * (s.value[j] - s.value[i]);
    }
    constexpr double kMinSpread2 = internal::kCoincidentM * internal::kCoincidentM;
    if (szz > kMinSpread2 * sw && std::isfinite(szv / szz)) slope[i] = szv / szz;
  }
  return slope;
}

}  // namespace

Result<IdwInterpolator> IdwInterpolator::Create(std::span<const PointSample> samples, const IdwOptions& options) {
  return internal::GuardAllocation([&]() -> Result<IdwInterpolator> {
    TS_RETURN_IF_ERROR(CheckOptions(options));
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    auto state = std::make_shared<State>();
    state->sites = internal::MergedSites(*live, {options.x_scale, options.y_scale});
    const internal::Sites& sites = state->sites;
    const auto [lo, hi] = std::minmax_element(sites.value.begin(), sites.value.end());
    state->lowest = *lo;
    state->highest = *hi;
    state->slope = options.vertical_gradients
                       ? VerticalSlopes(sites, static_cast<std::size_t>(options.gradient_neighbours))
                       : std::vector<double>(sites.size(), 0.0);
    state->intercept.resize(sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i) {
      state->intercept[i] = sites.value[i] - state->slope[i] * sites.z[i];
      state->sloped = state->sloped || state->slope[i] != 0;
    }
    return IdwInterpolator(options, std::move(state));
  });
}

std::size_t IdwInterpolator::site_count() const { return state_->sites.size(); }

Result<std::vector<double>> IdwInterpolator::Evaluate(std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<std::vector<double>> {
    TS_RETURN_IF_ERROR(internal::CheckPoints(points));
    std::vector<double> out(points.size());
    internal::EvaluatePointBlocks(points, State::BlockEvaluator(options_, *state_), out.data());
    return out;
  });
}

Result<ScalarField> IdwInterpolator::Evaluate(const GridSpec& grid) const {
  return internal::EvaluateField(grid, [this](const GridSpec& g, std::span<float> out) { return Evaluate(g, out); });
}

Status IdwInterpolator::Evaluate(const GridSpec& grid, std::span<float> out) const {
  TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
  if (out.size() != grid.size()) return Status::InvalidArgument("output size differs from the grid's");
  return internal::GuardAllocation([&]() -> Status {
    internal::EvaluateGridBlocks(grid, State::BlockEvaluator(options_, *state_), out.data());
    return Status::Ok();
  });
}

IdwOptions ClassicShepardOptions() {
  IdwOptions o;
  o.power = 2;
  o.k_nearest = 0;
  o.x_scale = 1;
  o.y_scale = 1;
  o.vertical_gradients = false;
  o.balance_along_x = false;
  return o;
}

}  // namespace ts::core
