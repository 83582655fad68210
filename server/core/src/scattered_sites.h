// The sites a scattered-data method works on (private to ts::core): live samples moved into the
// method's metric (x multiplied by x_scale and y by y_scale, so that distance is
// sqrt((dx*x_scale)^2 + (dy*y_scale)^2 + dz^2)) with coincident sensors merged. Plain values,
// thread-safe to share read-only.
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

// How much an along-tunnel (x) and an across-tunnel (y) metre count against a vertical one.
struct Metric {
  double x_scale = 1.0, y_scale = 1.0;
};

// `live` in `metric`. Sensors within kCoincidentM (in that metric) of the first sensor of a group
// form one site at their mean position with their mean value. Sites come in order of metric x.
// When `site_of` is given it receives, for each live sample in input order, the index of its site.
// O(n log n) for spread-out sensors. REQUIRES: finite samples, scales > 0.
Sites MergedSites(std::span<const PointSample> live, const Metric& metric,
                  std::vector<std::size_t>* site_of = nullptr);

}  // namespace ts::core::internal
