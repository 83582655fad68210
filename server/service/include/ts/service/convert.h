// Conversion between the wire messages (tunnelsight.v1) and the domain types the service computes
// with; request validation happens here, at the edge, so the frame builder sees only valid specs.
// Pure functions, thread-safe.
#pragma once

#include <cstddef>

#include "ts/core/experiment.h"
#include "ts/core/gas_calibration.h"
#include "ts/service/frame_builder.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

namespace v1 = ::tunnelsight::v1;

v1::ExperimentEntry ToProto(const store::ExperimentSummary& summary);

// Everything the client's ExperimentMetadata holds: info, tunnel, fire, ventilation, thresholds,
// ranges, the [derivation] table, record span, keyframe times, signal names and the sensors with
// their positions and sample counts; and, when given, the measured quantities' calibration.
v1::GetMetadataReply ToMetadataReply(const core::Experiment& experiment, const core::Calibration* calibration = nullptr);

// One quantity's calibration; `record` is the whole record's span (the default's and the whole fit's window).
void ToProto(const core::QuantityCalibration& calibration, const core::Range& record, v1::QuantityCalibration* out);

// The validated frame spec of `request` for an experiment in `tunnel`. Errors, each naming its
// field: time_s not finite; fields (see CheckFields); nx, ny or nz < 1; region corners not finite
// or lo > hi; more than `max_cells` grid points (kResourceExhausted, field: the largest of nx, ny,
// nz); values too large for one message (kResourceExhausted, field "fields").
// Without a region the grid spans the whole tunnel: [0, L] x [-W/2, W/2] x [0, H].
Result<FrameSpec> ToFrameSpec(const v1::GetFrameRequest& request, const core::Tunnel& tunnel, std::size_t max_cells);

// The reply for `frame`: each field's values as little-endian float32 bytes.
v1::GetFrameReply ToFrameReply(const Frame& frame);

}  // namespace ts::service
