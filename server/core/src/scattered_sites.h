// The sites a scattered-data method works on (private to ts::core): live samples moved into the
// method's metric (x multiplied by x_scale, so that distance is sqrt((dx*x_scale)^2 + dy^2 + dz^2))
// with coincident sensors merged. Plain values, thread-safe to share read-only.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ts/core/pile_interpolation.h"

namespace ts::core::internal {

// Structure of arrays, so that the evaluation kernels stream through contiguous memory.
struct Sites {
  std::vector<double> x, y, z;  // metric coordinates
  std::vector<double> value;
  std::size_t size() const { return value.size(); }
};

// `live` in the metric of `x_scale`. Sensors within kCoincidentM (in that metric) of the first
// sensor of a group form one site at their mean position with their mean value. Sites come in
// order of metric x. O(n log n) for spread-out sensors. REQUIRES: finite samples, x_scale > 0.
Sites MergedSites(std::span<const PointSample> live, double x_scale);

}  // namespace ts::core::internal
