// The one entry point for spatial interpolation: the samples of one quantity at one instant, onto a
// regular grid or a list of points, by a method chosen by name. Each method and what it promises
// (the general methods' defaults are tuned for tunnels, one set for every case: a metre across the
// tunnel counts as 0.3 m of height, see each method's header for why):
//
//   pile      The seed's method (pile_interpolation.h): linear in height within each vertical pile
//             of sensors, then linear along x between piles; y is not used. Exact on fields linear
//             in x and z sampled by piles. Outside: clamped (below the lowest sensor of a pile its
//             lowest value, beyond the outer piles the outer pile). Per point O(log piles + log
//             sensors).
//   idw       Inverse distance weighting of the 16 nearest sensors' nodal functions (each sensor's
//             value carried along its vertical gradient), power 1 (idw_interpolation.h). Exact at
//             the sensors, on constant fields and on fields linear in height; never outside the
//             samples' range. Outside: the mean of the nearest sensors' nodal functions, within
//             their range. Per point O(k) plus the candidates of its block.
//   rbf       Polyharmonic spline r with a linear term (rbf_interpolation.h). Exact at the sensors
//             and on linear fields. Outside: the linear trend plus a decaying kernel part; not
//             bounded by the samples' range. O(n^3) once, then per point O(n).
//   delaunay  Linear on a Delaunay tetrahedralisation (delaunay_interpolation.h, CGAL). Exact at the
//             sensors and on linear fields inside their hull; never outside the samples' range.
//             Outside: the value at the hull's nearest point. Degenerate sets are triangulated in
//             their plane or line. O(n log n) once per set of live positions (kept across calls in
//             an InterpolationCache), then per point a short walk from the previous point.
//   trend     The default (kDefaultInterpolationMethod): a plain method (`trend_background`, pile by
//             default) with a flame zone over the fire built from the scene's metadata, its amplitude
//             capped per instant by the thermocouples in it (trend_interpolation.h):
//             max(plain, T0 + a F) inside the zone. Exact at the sensors where the plain method is.
//             Falls back to the plain method, and FitTemperatureTrend says why, where the scene
//             does not support the trend (no scene, few sensors, no heat release, transverse
//             ventilation ...). Cost: the plain method's plus the zone's bounding box.
//
// Common to all: samples with a non-finite value or position are the instant's dropouts and are
// left out; with none left the call fails with kInvalidArgument "no live sensors at this instant".
// Sensor values are used as they are (a negative reading stays negative). Finite input never gives
// NaN or infinity. Pure functions (the cache aside, which is thread-safe): no I/O, safe from any
// number of threads.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "ts/core/delaunay_interpolation.h"
#include "ts/core/grid.h"
#include "ts/core/idw_interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/core/rbf_interpolation.h"
#include "ts/core/trend_interpolation.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::core {

enum class InterpolationMethod { kPile, kIdw, kRbf, kDelaunay, kTrend };

inline constexpr std::array kInterpolationMethods{InterpolationMethod::kPile, InterpolationMethod::kIdw,
                                                  InterpolationMethod::kRbf, InterpolationMethod::kDelaunay,
                                                  InterpolationMethod::kTrend};

// The method the server, the CLI and the wire use when none is named.
inline constexpr InterpolationMethod kDefaultInterpolationMethod = InterpolationMethod::kTrend;

// "pile", "idw", "rbf", "delaunay", "trend": the names used by the CLI, the wire and the docs.
std::string_view InterpolationMethodName(InterpolationMethod method);
// The method of that exact name; kInvalidArgument naming the known methods otherwise.
Result<InterpolationMethod> ParseInterpolationMethod(std::string_view name);

struct InterpolationOptions {
  double pile_x_tolerance_m = 1e-3;  // sensors closer than this in x form one pile (> 0)
  IdwOptions idw;
  RbfOptions rbf;
  DelaunayOptions delaunay;
  // The trend method: its scene (FieldModel::Create fills it from the experiment) and the plain
  // method under it (not kTrend).
  TrendOptions trend;
  InterpolationMethod trend_background = InterpolationMethod::kPile;
};

// What a method prepares from the live sensors' positions alone, kept for the next calls with the
// same live set (which changes only when dropouts change): Delaunay's triangulations, the last
// kKept of them. Thread-safe: one cache may serve concurrent frames of one experiment. Not
// copyable; share it by pointer.
class InterpolationCache {
 public:
  static constexpr std::size_t kKept = 4;

  InterpolationCache() = default;
  InterpolationCache(const InterpolationCache&) = delete;
  InterpolationCache& operator=(const InterpolationCache&) = delete;

  // The Delaunay interpolant of `samples` (errors as DelaunayInterpolator::Create), on a kept
  // triangulation of the same live positions and scales when there is one; a new one is kept.
  Result<DelaunayInterpolator> Delaunay(std::span<const PointSample> samples, const DelaunayOptions& options);
  // How many triangulations Delaunay() has built so far.
  std::size_t triangulations_built() const;

 private:
  mutable ts::Mutex mutex_;
  std::vector<std::shared_ptr<const internal::DelaunayMesh>> kept_ GUARDED_BY(mutex_);  // most recent first
  std::size_t built_ GUARDED_BY(mutex_) = 0;
};

struct InterpolatedField {
  ScalarField values;
  // Per grid point, the Euclidean distance in metres (unscaled, whatever the method's metric) to
  // the nearest live sensor: small where the field is measured, large where it is guessed.
  ScalarField nearest_sensor_m;
};

// `samples` interpolated onto every point of `grid` (values and distances in the grid's index
// order, clamped to the float range). Errors: kInvalidArgument for no live sample, bad options or a
// malformed grid; kResourceExhausted for a grid above 2^26 points (or too many sensors for rbf).
// `cache`, when given, keeps what can be reused by the next call with the same live sensors.
Result<InterpolatedField> Interpolate(InterpolationMethod method, std::span<const PointSample> samples,
                                      const GridSpec& grid, const InterpolationOptions& options = {},
                                      InterpolationCache* cache = nullptr);

// As Interpolate, into caller-owned storage, e.g. frame buffers reused across frames (the values
// are written in the grid's index order): `values` must hold grid.size() floats, and
// `nearest_sensor_m` either grid.size() floats or none, to skip that field when nobody asked for it.
// kInvalidArgument for other sizes. Allocates only per sensor, never per grid point.
Status InterpolateInto(InterpolationMethod method, std::span<const PointSample> samples, const GridSpec& grid,
                       const InterpolationOptions& options, std::span<float> values,
                       std::span<float> nearest_sensor_m, InterpolationCache* cache = nullptr);

// `samples` interpolated at each of `points`, in order. Errors as Interpolate, and kInvalidArgument
// for a non-finite point or one beyond 1e9 m.
Result<std::vector<double>> InterpolateAt(InterpolationMethod method, std::span<const PointSample> samples,
                                          std::span<const Vec3> points, const InterpolationOptions& options = {},
                                          InterpolationCache* cache = nullptr);

// The trend method's flame fit for these samples at one instant: whether it applies (and why not,
// FlameTrend::fallback), its amplitude and tilt. Errors as InterpolateAt's for the samples, and
// kInvalidArgument for bad trend options.
Result<FlameTrend> FitTemperatureTrend(std::span<const PointSample> samples, const InterpolationOptions& options);

}  // namespace ts::core
