// Inverse distance weighting (Shepard's method, modified for tunnels) for scattered sensors: the
// value at p is the weighted mean, over k near sensors (the nearest half upstream of p and half
// downstream), of each sensor's nodal function,
//   v_i + g_i * (z - z_i),   weights d_i^-power,
// clamped to the range of those k sensors' values. d is the distance in the anisotropic metric
// sqrt((dx * x_scale)^2 + (dy * y_scale)^2 + dz^2), and g_i the sensor's vertical gradient: the
// weighted least-squares slope of value against height over its nearest neighbours.
//
// Why: a tunnel fire's field is stratified in height and sampled in piles. The nodal functions
// carry each pile's vertical profile to the heights between and beyond its sensors (plain Shepard
// flattens it into steps); power 1 over the stations on either side (k = 16, eight from each side)
// makes the mean between two stations linear along the tunnel; an across-tunnel metre counting
// 0.3 m keeps a point off the centreline with the sensors at its height. With vertical_gradients
// off, k_nearest 0, power 2 and scales 1 it is the classic global method.
//
// Promises:
// - Exact at the sensors: a query within 1 um (in the metric) of a sensor returns its value.
// - Constant fields are reproduced exactly, and so are fields linear in height alone (v = a + b z)
//   within the range of the values used; every value lies within the range of the k sensors used,
//   so the field never leaves [min, max] of the samples (no overshoot, no negative values from
//   positive samples).
// - Outside the sensors' reach: every weight of the k nearest becomes alike, so the field tends to
//   the mean of their nodal functions (the plain mean of the sensors used without gradients),
//   clamped to their range. With a radius, a point with no sensor within the radius takes the value
//   of its nearest sensor.
// - Missing samples (non-finite value or position) are left out; sensors within 1 mm of each other
//   (in the metric) are merged into one at their mean position with their mean value.
// - Finite input gives finite output: no NaN or infinity is ever returned.
// Cost: O(n log n) to build, plus O(n^2) for the gradients; per point O(n) with every sensor
// (vectorised with AVX2). With k_nearest or a radius, O(n) per block of 64 points to pick the
// candidates that can be near any of them, then O(candidates) per point: in a tunnel, about the
// sensors of the nearest stations.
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

// The defaults are what the server uses for "idw": one set for every tunnel and experiment.
struct IdwOptions {
  // The exponent of the inverse distance, 0 < power <= 16. Integer powers 1 to 4 use the fast
  // vector kernel; any other power goes through std::pow, several times slower.
  double power = 1.0;
  // Use only the k nearest sensors of each point; 0 uses every sensor (the classic global method).
  // 16: two stations of eight heights.
  int k_nearest = 16;
  // Use only sensors within this distance (in the metric) of a point; 0 means no radius.
  double radius_m = 0.0;
  // How much an along-tunnel (x_scale) and an across-tunnel (y_scale) metre count against a
  // vertical one, each in [0.001, 1000]; 1 and 1 is the plain Euclidean distance.
  double x_scale = 1.0;
  double y_scale = 0.3;
  // With k_nearest: take up to half of the k from each side along the tunnel (sensors at or
  // upstream of the point's x, and downstream), each side's nearest, one side making up for the
  // other where it has fewer (near a portal). Without it, the k nearest, which beside a station
  // can all lie on the far side of it.
  bool balance_along_x = true;
  // Nodal functions with each sensor's vertical gradient (false: each sensor's plain value).
  bool vertical_gradients = true;
  // The neighbours a sensor's vertical gradient is fitted over (>= 1).
  int gradient_neighbours = 8;
};

// Shepard's classic global method: power 2, every sensor, Euclidean distance, no gradients, no
// balancing along x (the measured gases' spreading method, field_model.h, and a comparison case).
IdwOptions ClassicShepardOptions();

class IdwInterpolator {
 public:
  // kInvalidArgument "no live sensors at this instant" when no sample has a finite value and
  // position; kInvalidArgument for options out of range or a sensor beyond 1e9 m.
  static Result<IdwInterpolator> Create(std::span<const PointSample> samples, const IdwOptions& options = {});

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
  const IdwOptions& options() const { return options_; }

 private:
  struct State;
  IdwInterpolator(IdwOptions options, std::shared_ptr<const State> state)
      : options_(options), state_(std::move(state)) {}

  IdwOptions options_;
  std::shared_ptr<const State> state_;
};

}  // namespace ts::core
