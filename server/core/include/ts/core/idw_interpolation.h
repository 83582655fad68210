// Inverse distance weighting (Shepard's method) for scattered sensors: the value at p is the
// weighted mean of the sensors' values with weights d^-power, d the distance from p to a sensor in
// an anisotropic metric sqrt((dx * x_scale)^2 + dy^2 + dz^2).
//
// Promises:
// - Exact at the sensors: a query within 1 um (in the metric) of a sensor returns its value.
// - Constant fields are reproduced exactly; every value is a convex combination of sensor values,
//   so the field never leaves [min, max] of the samples (no overshoot, no negative values from
//   positive samples).
// - Outside the sensors' reach: the field tends to the plain mean of the sensors used, i.e. of all
//   sensors (or of the k nearest with k_nearest), as every weight becomes alike far away. With a
//   radius, a point with no sensor within the radius takes the value of its nearest sensor.
// - Missing samples (non-finite value or position) are left out; sensors within 1 mm of each other
//   (in the metric) are merged into one at their mean position with their mean value.
// - Finite input gives finite output: no NaN or infinity is ever returned.
// Cost: O(n log n) to build; per point O(n) with every sensor (vectorised with AVX2). With
// k_nearest or a radius, O(n) per block of 64 points to pick the candidates that can be near any
// of them, then O(candidates) per point: in a tunnel, about the sensors of the nearest stations.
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

struct IdwOptions {
  // The exponent of the inverse distance, 0 < power <= 16. Integer powers 1 to 4 use the fast
  // vector kernel; any other power goes through std::pow, several times slower.
  double power = 2.0;
  // Use only the k nearest sensors of each point; 0 uses every sensor (the classic global method).
  int k_nearest = 0;
  // Use only sensors within this distance (in the metric) of a point; 0 means no radius.
  double radius_m = 0.0;
  // How much an along-tunnel metre counts against a metre across or up, in [0.001, 1000]. The
  // default 1 is the plain Euclidean distance. Tunnels are long and thin, with sensor stations tens
  // of metres apart but sensors a metre apart in height; a scale below 1 (of the order of the
  // tunnel height over the station spacing, e.g. 0.1) keeps the vertical stratification between
  // stations instead of blending a station's heights together.
  double x_scale = 1.0;
};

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
