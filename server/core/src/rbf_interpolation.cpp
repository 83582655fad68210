#include "ts/core/rbf_interpolation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "affine_span.h"
#include "dense_solve.h"
#include "interpolation_input.h"
#include "point_blocks.h"
#include "scattered_sites.h"
#include "site_sums.h"

namespace ts::core {

// The spline in normalised coordinates q = (metric position - centre) / length, which keeps the
// kernel entries of order one and the system well scaled whatever the tunnel's size.
struct RbfInterpolator::State {
  std::vector<double> x, y, z, weight;  // sites in normalised coordinates, kernel weights
  std::size_t kernel_sites = 0;         // 0 when the field is constant (a single site)
  std::size_t merged_sites = 0;
  int terms = 1;
  RbfKernel kernel = RbfKernel::kLinear;
  double x_scale = 1, y_scale = 1;
  std::array<double, 3> centre{};
  double inv_length = 1;
  double constant = 0;                   // the linear part: constant + gradient . q
  std::array<double, 3> gradient{};

  class BlockEvaluator {
   public:
    explicit BlockEvaluator(const State& state) : state_(state) {}

    void operator()(const internal::PointBlock& world, double* values) const {
      internal::PointBlock q;
      q.count = world.count;
      const State& s = state_;
      for (int b = 0; b < internal::kBlock; ++b) {
        q.x[b] = (world.x[b] * s.x_scale - s.centre[0]) * s.inv_length;
        q.y[b] = (world.y[b] * s.y_scale - s.centre[1]) * s.inv_length;
        q.z[b] = (world.z[b] - s.centre[2]) * s.inv_length;
        values[b] = s.constant + s.gradient[0] * q.x[b] + s.gradient[1] * q.y[b] + s.gradient[2] * q.z[b];
      }
      if (s.kernel_sites == 0) return;
      const internal::SiteArrays sites{s.x.data(), s.y.data(), s.z.data(), s.weight.data(), s.kernel_sites};
      if (s.kernel == RbfKernel::kLinear)
        internal::AddLinearSums(sites, q, values);
      else
        internal::AddCubicSums(sites, q, values);
    }

   private:
    const State& state_;
  };
};

namespace {

double Kernel(RbfKernel kernel, double r2) { return kernel == RbfKernel::kLinear ? std::sqrt(r2) : r2 * std::sqrt(r2); }

}  // namespace

Result<RbfInterpolator> RbfInterpolator::Create(std::span<const PointSample> samples, const RbfOptions& options) {
  return internal::GuardAllocation([&]() -> Result<RbfInterpolator> {
    TS_RETURN_IF_ERROR(internal::CheckXScale(options.x_scale));
    TS_RETURN_IF_ERROR(internal::CheckYScale(options.y_scale));
    if (options.kernel != RbfKernel::kLinear && options.kernel != RbfKernel::kCubic)
      return Status::InvalidArgument("rbf: unknown kernel");
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    const internal::Sites sites = internal::MergedSites(*live, {options.x_scale, options.y_scale});
    const std::size_t n = sites.size();
    if (n > kMaxSites) return Status::ResourceExhausted("rbf: more than 2000 sensors");

    auto state = std::make_shared<State>();
    state->merged_sites = n;
    state->x_scale = options.x_scale;
    state->y_scale = options.y_scale;
    state->kernel = options.kernel;
    // Solving for the deviation from the mean keeps a constant field exactly constant (zero
    // right-hand side, zero solution).
    const double mean = std::accumulate(sites.value.begin(), sites.value.end(), 0.0) / static_cast<double>(n);
    state->constant = mean;

    const std::array<const std::vector<double>*, 3> axes{&sites.x, &sites.y, &sites.z};
    double length = 0;
    for (int a = 0; a < 3; ++a) {
      const auto [lo, hi] = std::minmax_element(axes[a]->begin(), axes[a]->end());
      state->centre[a] = std::accumulate(axes[a]->begin(), axes[a]->end(), 0.0) / static_cast<double>(n);
      length = std::max(length, *hi - *lo);
    }
    if (n == 1 || !(length > 0)) return RbfInterpolator(options, std::move(state));
    state->inv_length = 1.0 / length;

    state->x.resize(n);
    state->y.resize(n);
    state->z.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      state->x[i] = (sites.x[i] - state->centre[0]) * state->inv_length;
      state->y[i] = (sites.y[i] - state->centre[1]) * state->inv_length;
      state->z[i] = (sites.z[i] - state->centre[2]) * state->inv_length;
    }
    const std::vector<internal::Direction> directions = internal::SpanningDirections(
        state->x, state->y, state->z, {0, 0, 0}, internal::kCoincidentM * state->inv_length);
    const std::size_t m = 1 + directions.size();
    const std::size_t size = n + m;

    // [ K  P ] [w]   [v - mean]
    // [ P' 0 ] [a] = [   0    ]   with K_ij = phi(|q_i - q_j|) and P_i = (1, e_1 . q_i, ...).
    std::vector<double> a(size * size, 0.0), rhs(size, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const double dx = state->x[i] - state->x[j], dy = state->y[i] - state->y[j],
                     dz = state->z[i] - state->z[j];
        a[i * size + j] = a[j * size + i] = Kernel(options.kernel, dx * dx + dy * dy + dz * dz);
      }
      a[i * size + n] = a[n * size + i] = 1.0;
      for (std::size_t d = 0; d < directions.size(); ++d) {
        const internal::Direction& e = directions[d];
        const double t = e[0] * state->x[i] + e[1] * state->y[i] + e[2] * state->z[i];
        a[i * size + n + 1 + d] = a[(n + 1 + d) * size + i] = t;
      }
      rhs[i] = sites.value[i] - mean;
    }
    TS_RETURN_IF_ERROR(internal::SolveDenseInPlace(a, rhs));
    if (!std::all_of(rhs.begin(), rhs.end(), [](double v) { return std::isfinite(v); }))
      return Status::Internal("rbf: the system's solution is not finite");

    state->weight.assign(rhs.begin(), rhs.begin() + static_cast<std::ptrdiff_t>(n));
    state->kernel_sites = n;
    state->terms = static_cast<int>(m);
    state->constant += rhs[n];
    for (std::size_t d = 0; d < directions.size(); ++d)
      for (int c = 0; c < 3; ++c) state->gradient[c] += rhs[n + 1 + d] * directions[d][c];
    return RbfInterpolator(options, std::move(state));
  });
}

std::size_t RbfInterpolator::site_count() const { return state_->merged_sites; }

int RbfInterpolator::polynomial_terms() const { return state_->terms; }

Result<std::vector<double>> RbfInterpolator::Evaluate(std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<std::vector<double>> {
    TS_RETURN_IF_ERROR(internal::CheckPoints(points));
    std::vector<double> out(points.size());
    internal::EvaluatePointBlocks(points, State::BlockEvaluator(*state_), out.data());
    return out;
  });
}

Result<ScalarField> RbfInterpolator::Evaluate(const GridSpec& grid) const {
  return internal::EvaluateField(grid, [this](const GridSpec& g, std::span<float> out) { return Evaluate(g, out); });
}

Status RbfInterpolator::Evaluate(const GridSpec& grid, std::span<float> out) const {
  TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
  if (out.size() != grid.size()) return Status::InvalidArgument("output size differs from the grid's");
  return internal::GuardAllocation([&]() -> Status {
    internal::EvaluateGridBlocks(grid, State::BlockEvaluator(*state_), out.data());
    return Status::Ok();
  });
}

}  // namespace ts::core
