// Regular grids and scalar fields on them: the shape of every frame the server computes.
// Plain values, no I/O, safe to share read-only between threads.
#pragma once

#include <cstddef>
#include <vector>

#include "ts/core/experiment.h"

namespace ts::core {

// Points origin + (i*spacing.x, j*spacing.y, k*spacing.z) for 0 <= i < nx, 0 <= j < ny, 0 <= k < nz.
// Values are laid out with x outermost and z innermost: index = (i*ny + j)*nz + k, so that one
// cross-section of the tunnel (fixed i) is contiguous.
struct GridSpec {
  Vec3 origin;
  Vec3 spacing;
  int nx = 0, ny = 0, nz = 0;

  // A grid of n points per axis spanning [lo, hi] with both ends included (n == 1 puts the single
  // point at lo). REQUIRES: every n >= 1.
  static GridSpec Spanning(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz);

  std::size_t size() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * ny + j) * nz + k;
  }
  Vec3 Point(int i, int j, int k) const {
    return {origin.x + i * spacing.x, origin.y + j * spacing.y, origin.z + k * spacing.z};
  }
};

// One value per grid point; NaN where the field is unknown.
struct ScalarField {
  GridSpec grid;
  std::vector<float> values;
};

}  // namespace ts::core
