#include "ts/core/idw_interpolation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "interpolation_input.h"
#include "point_blocks.h"
#include "scattered_sites.h"
#include "site_sums.h"

namespace ts::core {
namespace {

constexpr double kAtSite2 = internal::kAtSiteM * internal::kAtSiteM;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Neighbour {
  double d2;          // squared distance in the metric
  std::size_t site;
};

}  // namespace

struct IdwInterpolator::State {
  internal::Sites sites;
  double lowest = 0, highest = 0;  // the range of the sites' values

  internal::SiteArrays Arrays() const {
    return {sites.x.data(), sites.y.data(), sites.z.data(), sites.value.data(), sites.size()};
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
      if (options_.k_nearest > 0 || options_.radius_m > 0) {
        Local(q, values);
      } else {
        Global(q, values);
      }
    }

   private:
    void Global(const internal::PointBlock& q, double* values) {
      internal::InverseDistanceSums(state_.Arrays(), options_.power, q, sum_w_, sum_wv_, min_d2_);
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
    // greatest distance cannot be among the k nearest of any point of the block.
    void Local(const internal::PointBlock& q, double* values) {
      const internal::Sites& sites = state_.sites;
      const std::size_t n = sites.size();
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
        const std::array<double, 3> p{sites.x[s], sites.y[s], sites.z[s]};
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
      order_ = greatest_;
      std::nth_element(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(k - 1), order_.end());
      const double kth = options_.k_nearest > 0 ? order_[k - 1] : kInf;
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
          const double dx = sites.x[s] - q.x[b], dy = sites.y[s] - q.y[b], dz = sites.z[s] - q.z[b];
          const Neighbour nb{dx * dx + dy * dy + dz * dz, s};
          if (nb.d2 < nearest.d2) nearest = nb;
          if (nb.d2 <= r2) near_.push_back(nb);
        }
        if (nearest.d2 < kAtSite2 || near_.empty()) {
          values[b] = sites.value[nearest.site];
          continue;
        }
        if (near_.size() > k)
          std::nth_element(near_.begin(), near_.begin() + static_cast<std::ptrdiff_t>(k - 1), near_.end(),
                           [](const Neighbour& x, const Neighbour& y) { return x.d2 < y.d2; });
        double sum_w = 0, sum_wv = 0;
        for (std::size_t m = 0; m < std::min(k, near_.size()); ++m) {
          const double w = options_.power == 2.0 ? 1.0 / near_[m].d2 : std::pow(near_[m].d2, exponent);
          sum_w += w;
          sum_wv += w * sites.value[near_[m].site];
        }
        const double v = sum_wv / sum_w;
        values[b] = (sum_w > 0 && std::isfinite(v)) ? state_.Bounded(v) : sites.value[nearest.site];
      }
    }

    const IdwOptions& options_;
    const State& state_;
    double sum_w_[internal::kBlock]{}, sum_wv_[internal::kBlock]{}, min_d2_[internal::kBlock]{};
    // Scratch reused across blocks, so that a call allocates per site, not per point.
    std::vector<double> least_, greatest_, order_;
    std::vector<std::size_t> candidates_;
    std::vector<Neighbour> near_;
  };
};

namespace {

Status CheckOptions(const IdwOptions& o) {
  if (!(o.power > 0 && o.power <= 16)) return Status::InvalidArgument("idw power must lie in (0, 16]");
  if (o.k_nearest < 0) return Status::InvalidArgument("idw k_nearest must be >= 0");
  if (!(o.radius_m >= 0 && std::isfinite(o.radius_m))) return Status::InvalidArgument("idw radius_m must be >= 0");
  return internal::CheckXScale(o.x_scale);
}

}  // namespace

Result<IdwInterpolator> IdwInterpolator::Create(std::span<const PointSample> samples, const IdwOptions& options) {
  return internal::GuardAllocation([&]() -> Result<IdwInterpolator> {
    TS_RETURN_IF_ERROR(CheckOptions(options));
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    auto state = std::make_shared<State>();
    state->sites = internal::MergedSites(*live, options.x_scale);
    const auto [lo, hi] = std::minmax_element(state->sites.value.begin(), state->sites.value.end());
    state->lowest = *lo;
    state->highest = *hi;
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
  return internal::GuardAllocation([&]() -> Result<ScalarField> {
    TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
    ScalarField field{grid, std::vector<float>(grid.size())};
    TS_RETURN_IF_ERROR(Evaluate(grid, field.values));
    return field;
  });
}

Status IdwInterpolator::Evaluate(const GridSpec& grid, std::span<float> out) const {
  TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
  if (out.size() != grid.size()) return Status::InvalidArgument("output size differs from the grid's");
  return internal::GuardAllocation([&]() -> Status {
    internal::EvaluateGridBlocks(grid, State::BlockEvaluator(options_, *state_), out.data());
    return Status::Ok();
  });
}

}  // namespace ts::core
