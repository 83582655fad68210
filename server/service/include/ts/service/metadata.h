// Facts about an experiment that the metadata reply carries beyond its stored info: the time span
// of the record and the keyframe times (the data's own sample times). Pure, thread-safe.
#pragma once

#include <vector>

#include "ts/core/experiment.h"

namespace ts::service {

// [first, last] sample time over every sensor's series; {0, 0} when there is no sample at all.
core::Range RecordSpan(const core::Experiment& experiment);

// The sorted, distinct union of the sample times of the sensors that feed the temperature field:
// the times at which a frame is exact rather than interpolated in time.
std::vector<double> KeyframeTimes(const core::Experiment& experiment);

}  // namespace ts::service
