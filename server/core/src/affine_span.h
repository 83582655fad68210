// The directions a set of points can determine (private to ts::core): an orthonormal basis of the
// points' affine hull, found by pivoting on the point farthest from the hull built so far. A
// direction along which every point lies within `tolerance` of that hull is left out, so
// collinear points give one direction and coplanar points two. O(n) per direction, thread-safe.
#pragma once

#include <array>
#include <span>
#include <vector>

namespace ts::core::internal {

using Direction = std::array<double, 3>;

// REQUIRES: x, y, z of equal size; `centre` a point of the hull (e.g. the centroid).
std::vector<Direction> SpanningDirections(std::span<const double> x, std::span<const double> y,
                                          std::span<const double> z, const Direction& centre,
                                          double tolerance);

}  // namespace ts::core::internal
