// Conversion between the query messages (ProbeRequest ... ServerStatusReply) and the service's
// domain specs and the core's answers. Requests are validated here, at the edge, against the
// experiment they name and the limits of query_limits.h; every error names its request field.
// Pure functions, thread-safe.
#pragma once

#include <optional>
#include <string>

#include "ts/core/experiment.h"
#include "ts/core/interpolation.h"
#include "ts/metrics/snapshot.h"
#include "ts/service/query_handlers.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::service {

namespace v1 = ::tunnelsight::v1;

// "trend" (also "", the default), "pile", "idw", "rbf" or "delaunay"; kInvalidArgument, field "method", naming the known methods.
Result<core::InterpolationMethod> ToMethod(const std::string& name);

// Errors: time_s not finite; fields empty or unknown ("fields"); points empty, not finite or
// outside the tunnel (kInvalidArgument) or more than kMaxProbePoints (kResourceExhausted), field
// "points"; method.
Result<ProbeSpec> ToProbeSpec(const v1::ProbeRequest& request, const core::Experiment& experiment);
// Errors: time_s; from_m not finite or outside the tunnel; direction not finite or zero;
// fixed_step_m negative or not finite; method.
Result<VisibilitySpec> ToVisibilitySpec(const v1::VisibilityRequest& request, const core::Experiment& experiment);
// Errors: waypoints empty, not finite, outside the tunnel, without a time when there is no speed
// (kInvalidArgument) or more than kMaxRouteWaypoints (kResourceExhausted); speed_m_s not positive;
// start_time_s not finite; mode, activity, rule, method unknown; band_sigmas negative or not
// finite. Without start_time_s the walk leaves at the start of the record; with band_sigmas the
// answer has a FED band.
Result<DoseSpec> ToDoseSpec(const v1::DoseRequest& request, const core::Experiment& experiment);
// As ToDoseSpec, with speed_m_s required; and from_s, to_s (finite, from_s <= to_s), every_s
// (positive; at most kMaxSweepDepartures starts, else kResourceExhausted).
Result<SweepSpec> ToSweepSpec(const v1::SweepRequest& request, const core::Experiment& experiment,
                              std::size_t max_total_steps = core::kMaxSweepSteps);

v1::ProbeReply ToProbeReply(const ProbeSpec& spec, const ProbeAnswer& answer);
v1::VisibilityReply ToVisibilityReply(const core::VisibilityAnswer& answer);
v1::DoseReply ToDoseReply(const core::DoseAnswer& answer);
v1::SweepReply ToSweepReply(const core::SweepAnswer& answer);
v1::SensorSeriesReply ToSensorSeriesReply(const core::Sensor& sensor);

// The reply from the snapshot the metrics are made from too (so `tunnelsight status` and the
// Prometheus text agree); counts beyond the reply's 32-bit fields are clamped.
v1::ServerStatusReply ToServerStatusReply(const metrics::Snapshot& snapshot);
// Sets the stream's counters (fields 7-11) of `reply`.
void SetStreamFacts(const metrics::StreamFacts& facts, v1::ServerStatusReply& reply);

}  // namespace ts::service
