// Radial basis function interpolation of scattered sensors: the polyharmonic spline
//   s(p) = sum_i w_i phi(|p - c_i|) + a_0 + a . p,   phi(r) = r (default) or r^3,
// through every sensor, with the moment conditions sum_i w_i = 0 and sum_i w_i c_i = 0, distances
// taken in the anisotropic metric sqrt((dx * x_scale)^2 + (dy * y_scale)^2 + dz^2). Solved once per
// Create by a dense LU factorisation with partial pivoting of the (n + m) x (n + m) saddle system.
//
// Why r by default: the cubic's smoothness makes it overshoot near the steep fronts a fire makes
// (leaving out one pile of the Memorial data, r^3 errs several times more than r: see
// docs/bench/speed-vs-error.md); r is the lowest-order polyharmonic kernel, and in 1-D it is
// exactly piecewise-linear interpolation.
// Why the metric: a tunnel is long and thin and stratified in height, its sensors in piles; a metre
// along or across the tunnel counts as 0.3 m of height by default, so that the spline follows the
// layers between stations instead of blending a station's heights together.
//
// Promises:
// - Interpolates the (merged) samples exactly, to rounding.
// - Reproduces every linear field a + b x + c y + d z exactly, everywhere, when the sensors span
//   all three directions (then the kernel weights vanish and only the linear term is left).
// - Degenerate geometry stays well posed. Sensors within 1 mm of each other (in the metric) are
//   merged at their mean position with their mean value. The linear term keeps only the
//   directions the sensors determine: an orthonormal basis of their affine hull, where a direction
//   counts when some sensor lies more than 1 mm off the hull of the others. So coplanar sensors
//   (e.g. all on the centreline, y = 0) keep two directions and the field does not trend across the
//   plane; collinear sensors keep one; a single sensor gives a constant field. Fields linear within
//   the sensors' hull are then reproduced exactly, and constant along the missing directions.
// - Outside the sensors' reach the field continues as the fitted linear trend plus the kernel sum,
//   whose moment conditions cancel its growth: far away the kernel part of r decays (like 1/d) and
//   that of r^3 grows at most linearly, so s follows the linear trend. It is not bounded by the
//   samples' range: it can overshoot (e.g. fall below ambient) near steep gradients and beyond the
//   sensors. Callers that need a physical range clamp afterwards.
// - Missing samples (non-finite value or position) are left out. Finite input gives finite output.
// Cost: O(n^3 / 3) to build (about 1 ms for 200 sensors), at most 2000 sensors after merging;
// per point O(n) (vectorised: about 0.6 ns per sensor and point with AVX2).
//
// Immutable once created: Evaluate may be called from many threads at once. Errors are values.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "ts/core/grid.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core {

enum class RbfKernel { kLinear, kCubic };  // phi(r) = r, phi(r) = r^3

// The defaults are what the server uses for "rbf": one set for every tunnel and experiment.
struct RbfOptions {
  RbfKernel kernel = RbfKernel::kLinear;
  // How much an along-tunnel (x_scale) and an across-tunnel (y_scale) metre count against a
  // vertical one, each in [0.001, 1000]; 1 and 1 is the plain Euclidean distance. Linear fields are
  // reproduced exactly whatever the scales.
  double x_scale = 0.3;
  double y_scale = 0.3;
};

class RbfInterpolator {
 public:
  // The most sensors (after merging) a system is solved for: the solve is O(n^3).
  static constexpr std::size_t kMaxSites = 2000;

  // kInvalidArgument "no live sensors at this instant" when no sample has a finite value and
  // position; kInvalidArgument for a scale out of range or a sensor beyond 1e9 m;
  // kResourceExhausted above kMaxSites; kInternal if the system is numerically singular.
  static Result<RbfInterpolator> Create(std::span<const PointSample> samples, const RbfOptions& options = {});

  // One value per point, in order. kInvalidArgument for a non-finite point or one beyond 1e9 m.
  Result<std::vector<double>> Evaluate(std::span<const Vec3> points) const;
  // Every grid point in the grid's index order (values clamped to the float range).
  // kInvalidArgument or kResourceExhausted for a grid that is malformed or larger than 2^26 points.
  Result<ScalarField> Evaluate(const GridSpec& grid) const;
  // As above, into caller-owned storage of grid.size() floats (a frame buffer reused across frames
  // saves the allocation); kInvalidArgument when the size differs. No allocation.
  Status Evaluate(const GridSpec& grid, std::span<float> out) const;

  // The number of sensors after coincident ones were merged.
  std::size_t site_count() const;
  // The terms of the polynomial part: 1 (constant) plus one per direction the sensors determine.
  int polynomial_terms() const;
  const RbfOptions& options() const { return options_; }

 private:
  struct State;
  RbfInterpolator(RbfOptions options, std::shared_ptr<const State> state)
      : options_(options), state_(std::move(state)) {}

  RbfOptions options_;
  std::shared_ptr<const State> state_;
};

}  // namespace ts::core
