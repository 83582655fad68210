// Temporal interpolation of one sensor's series: the value a sensor had at any time t.
// Pure functions, thread-safe.
#pragma once

#include <optional>

#include "ts/core/experiment.h"

namespace ts::core {

// The value of `series` at time `t_s`: linear between the nearest finite samples on either side of
// t (a dropout is skipped, never read as zero), clamped to the first or last finite sample outside
// them. nullopt when the series holds no finite sample. O(log n).
std::optional<double> SampleAt(const Series& series, double t_s);

}  // namespace ts::core
