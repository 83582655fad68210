// A regular grid of field values as the server sends it (a scene's, a difference section's). Plain
// value, thread-safe.
#pragma once

#include <array>
#include <cstddef>

namespace ts::client {

// Point (i, j, k) is at origin + (i, j, k) * spacing; values index (i * ny + j) * nz + k.
struct Grid {
  std::array<double, 3> origin_m{}, spacing_m{};
  int nx = 0, ny = 0, nz = 0;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny * nz; }
};

}  // namespace ts::client
