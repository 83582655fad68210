// Facts about an experiment that the metadata reply carries beyond its stored info: the keyframe
// times (the data's own sample times); the record's span is core::RecordSpan. Pure, thread-safe.
#pragma once

#include <vector>

#include "ts/core/experiment.h"

namespace ts::service {

// The sorted, distinct union of the sample times of the sensors that feed the temperature field:
// the times at which a frame is exact rather than interpolated in time.
std::vector<double> KeyframeTimes(const core::Experiment& experiment);

}  // namespace ts::service
