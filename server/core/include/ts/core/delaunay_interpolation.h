// Linear interpolation on a Delaunay triangulation of scattered sensors (CGAL's, exact predicates):
// inside the sensors' convex hull the value at p is the barycentric mean of the values at the
// corners of the tetrahedron holding p; outside it, the value at the point of the hull nearest to p
// (or, as an option, the nearest sensor's value). Positions are taken in the anisotropic metric
// (x * x_scale, y * y_scale, z), both for the triangulation and for "nearest".
//
// Why the hull's nearest point outside: it is continuous with the inside (griddata's NaN filled by
// the nearest sensor jumps at the hull) and, in the tunnel metric, moves a point off the
// centreline sideways onto the sensors at its height. Measured against the nearest sensor in
// docs/bench/speed-vs-error.md (the "delaunay-nearest" rows).
//
// Promises:
// - Exact at the sensors, and on every linear field a + b x + c y + d z inside the hull.
// - Degenerate sets: the triangulation lives in the sensors' affine hull (directions along which
//   every sensor lies within 1 mm of the others are left out): coplanar sensors (e.g. all on the
//   centreline) are triangulated in their plane, collinear ones interpolated along their line, a
//   single sensor gives a constant; a point off that hull takes the value at its projection, so the
//   field is constant along the missing directions.
// - Every value is a convex combination of sensor values: the field never leaves [min, max] of the
//   samples. Finite input gives finite output.
// - Missing samples (non-finite value or position) are left out; sensors within 1 mm of each other
//   (in the metric) are merged at their mean position with their mean value.
// Cost: O(n log n) to triangulate (once per set of live positions: Create reuses a triangulation
// handed to it, see InterpolationCache in interpolation.h); per point a walk from the previous
// point's tetrahedron (grid points are visited in order) and, outside, a walk over the hull's
// facets from the previous point's facet: a few hundred nanoseconds.
//
// Immutable once created: Evaluate may be called from many threads at once (each call keeps its
// own walk). Errors are values.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "ts/core/grid.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core {

namespace internal {
class DelaunayMesh;  // the triangulation of one set of live positions; immutable, shareable
}  // namespace internal

enum class DelaunayOutside { kNearestHullPoint, kNearestSensor };

// The defaults are what the server uses for "delaunay": one set for every tunnel and experiment.
struct DelaunayOptions {
  // How much an along-tunnel (x_scale) and an across-tunnel (y_scale) metre count against a
  // vertical one, each in [0.001, 1000]. Inside the hull the value depends only on which
  // tetrahedra the triangulation forms; outside, the scales decide which hull point is nearest.
  double x_scale = 1.0;
  double y_scale = 0.3;
  DelaunayOutside outside = DelaunayOutside::kNearestHullPoint;
};

class DelaunayInterpolator {
 public:
  // kInvalidArgument "no live sensors at this instant" when no sample has a finite value and
  // position; kInvalidArgument for a scale out of range or a sensor beyond 1e9 m.
  static Result<DelaunayInterpolator> Create(std::span<const PointSample> samples,
                                             const DelaunayOptions& options = {});
  // As Create, on the first of `kept` that was built for exactly the same live positions (in the
  // same order) and scales, e.g. another instant of the same live sensors; triangulates anew when
  // none was.
  static Result<DelaunayInterpolator> Create(std::span<const PointSample> samples, const DelaunayOptions& options,
                                             std::span<const std::shared_ptr<const internal::DelaunayMesh>> kept);

  // One value per point, in order. kInvalidArgument for a non-finite point or one beyond 1e9 m.
  Result<std::vector<double>> Evaluate(std::span<const Vec3> points) const;
  // Every grid point in the grid's index order (values clamped to the float range).
  // kInvalidArgument or kResourceExhausted for a grid that is malformed or larger than 2^26 points.
  Result<ScalarField> Evaluate(const GridSpec& grid) const;
  // As above, into caller-owned storage of grid.size() floats; kInvalidArgument when the size differs.
  Status Evaluate(const GridSpec& grid, std::span<float> out) const;

  // The number of sensors after coincident ones were merged.
  std::size_t site_count() const;
  // The dimension of the sensors' affine hull: 0 (one site), 1, 2 or 3.
  int dimension() const;
  // The triangulation, to hand to Create for another instant.
  const std::shared_ptr<const internal::DelaunayMesh>& mesh() const { return mesh_; }
  const DelaunayOptions& options() const { return options_; }

 private:
  DelaunayInterpolator(DelaunayOptions options, std::shared_ptr<const internal::DelaunayMesh> mesh,
                       std::vector<double> values)
      : options_(options), mesh_(std::move(mesh)), values_(std::move(values)) {}

  DelaunayOptions options_;
  std::shared_ptr<const internal::DelaunayMesh> mesh_;
  std::vector<double> values_;  // per site
};

}  // namespace ts::core
