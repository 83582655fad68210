// Input checks shared by the spatial interpolators (private to ts::core): which samples are live,
// which query points, grids and metrics are acceptable, and the tolerances every method documents.
// Pure functions, thread-safe; failures are returned as Status, never thrown.
#pragma once

#include <cstddef>
#include <new>
#include <span>
#include <vector>

#include "ts/core/grid.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core::internal {

// Coordinates beyond this (a million kilometres) are refused: it keeps every distance, power and
// cubic term of the methods far from overflow, so finite input gives finite output.
inline constexpr double kMaxCoordinateM = 1e9;
// Sensors closer than this in a method's metric are one site (their samples are averaged).
inline constexpr double kCoincidentM = 1e-3;
// A query closer than this to a site, in the method's metric, is "at" the site.
inline constexpr double kAtSiteM = 1e-6;
// The accepted range of the metric's along- and across-tunnel scales (x_scale, y_scale).
inline constexpr double kMinXScale = 1e-3;
inline constexpr double kMaxXScale = 1e3;
// Larger grids are refused (two float fields of this size already take 512 MiB).
inline constexpr double kMaxGridPoints = 67108864.0;  // 2^26

// The samples whose value and position are finite, in input order. kInvalidArgument "no live
// sensors at this instant" when there are none, or when a live position exceeds kMaxCoordinateM.
Result<std::vector<PointSample>> LiveSamples(std::span<const PointSample> samples);

// OK when every point is finite and within kMaxCoordinateM.
Status CheckPoints(std::span<const Vec3> points);
// OK when the counts are >= 0, the size is at most kMaxGridPoints, and origin, spacing and the far
// corner are finite and within kMaxCoordinateM.
Status CheckGrid(const GridSpec& grid);
// OK when kMinXScale <= x_scale <= kMaxXScale.
Status CheckXScale(double x_scale);
// The same for y_scale.
Status CheckYScale(double y_scale);

// Converts a computed value to a field value: clamped to the float range, so that a finite double
// never becomes an infinite float.
float ToFieldValue(double v);

// Runs `body` (returning Status or Result<T>) and turns an allocation failure into
// kResourceExhausted, so that no exception leaves the library.
template <typename Body>
auto GuardAllocation(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Status::ResourceExhausted("out of memory while interpolating");
  }
}

// A whole field over `grid`, filled by `fill(grid, out)` (an interpolator's Evaluate into a span):
// the grid checked, the values allocated, an allocation failure kResourceExhausted.
template <typename Fill>
Result<ScalarField> EvaluateField(const GridSpec& grid, Fill&& fill) {
  return GuardAllocation([&]() -> Result<ScalarField> {
    TS_RETURN_IF_ERROR(CheckGrid(grid));
    ScalarField field{grid, std::vector<float>(grid.size())};
    TS_RETURN_IF_ERROR(fill(grid, std::span<float>(field.values)));
    return field;
  });
}

}  // namespace ts::core::internal
