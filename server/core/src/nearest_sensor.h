// Distance from every grid point to the nearest live sensor (private to ts::core): the field a
// viewer uses to show where interpolated values are guessed. Plain Euclidean metres, whatever
// metric the interpolation used. Thread-safe, no shared state.
#pragma once

#include <span>

#include "ts/core/grid.h"
#include "ts/core/pile_interpolation.h"

namespace ts::core::internal {

// Writes one float per grid point, in index order, into `out`. Sensors are pruned per x-column (only
// those that can be nearest for some point of the column) and per (x, y) row, so a tunnel grid with
// sensor piles costs about one pile's sensors per point. REQUIRES: `live` non-empty and finite,
// out.size() == grid.size().
void NearestSensorDistances(std::span<const PointSample> live, const GridSpec& grid, std::span<float> out);

}  // namespace ts::core::internal
