// The analysis requests (HistoryRequest, FrontRequest, CompareRequest, DifferenceRequest; proto/README.md,
// "Analysis"): checked at the edge against the experiments they name and the limits of
// query_limits.h, answered by the core's analyses (ts/core/analysis.h), and put into their replies.
// Every refusal names its request field. Thread-safe (the lookup is the service's caches).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ts/core/interpolation.h"
#include "ts/service/field_model_cache.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::service {

// The model of the experiment `name` by `method`; the refusal (unknown experiment, ...) names `field`.
using ModelLookup = std::function<Result<FieldModelCache::Entry>(
    const std::string& name, core::InterpolationMethod method, const std::string& field)>;

// The times a span stands for in `experiment` (from/to absent: the record's ends; every 0: the
// experiment's keyframe times in [from, to], or from alone when none lies there); at most
// `max_times`, else RESOURCE_EXHAUSTED "times.every_s". Errors name "times.from_s", "times.to_s",
// "times.every_s".
Result<std::vector<double>> SpanTimes(const ::tunnelsight::v1::TimeSpan& span, const core::Experiment& experiment,
                                      std::size_t max_times);

// The reply envelope's body, or an error envelope.
::tunnelsight::v1::Envelope AnswerHistory(const ::tunnelsight::v1::HistoryRequest& request, const ModelLookup& lookup);
::tunnelsight::v1::Envelope AnswerFront(const ::tunnelsight::v1::FrontRequest& request, const ModelLookup& lookup);
::tunnelsight::v1::Envelope AnswerCompare(const ::tunnelsight::v1::CompareRequest& request, const ModelLookup& lookup);
::tunnelsight::v1::Envelope AnswerDifference(const ::tunnelsight::v1::DifferenceRequest& request,
                                             const ModelLookup& lookup);

}  // namespace ts::service
