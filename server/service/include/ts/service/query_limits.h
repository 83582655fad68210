// The size limits of the query requests (proto/README.md, "Queries"): one place for every number,
// so that the service, its tests and the documentation agree. A request beyond a limit is answered
// with RESOURCE_EXHAUSTED naming the field, before any computation starts.
#pragma once

#include <cstddef>

#include "ts/core/query_checks.h"

namespace ts::service {

// ProbeRequest.points.
inline constexpr std::size_t kMaxProbePoints = 10'000;
// DoseRequest.waypoints and SweepRequest.waypoints.
inline constexpr std::size_t kMaxRouteWaypoints = 100'000;
// Sub-steps one walk is cut into (core::DoseQuery::max_steps); per departure in a sweep.
inline constexpr std::size_t kMaxRouteSteps = 200'000;
// The analysis requests (analysis_requests.h): HistoryRequest.points and CompareRequest.points.
inline constexpr std::size_t kMaxAnalysisPoints = 1'000;
// Times of one analysis (TimeSpan).
inline constexpr std::size_t kMaxAnalysisTimes = 100'000;
// Values one analysis computes: points x times x fields (history), x points x times (front); a
// standing dose counts its 1 s sub-steps.
inline constexpr std::size_t kMaxAnalysisValues = 4'000'000;
// FrontRequest.nx.
inline constexpr std::size_t kMaxFrontPoints = 4'000;
// DifferenceRequest.nu and nv.
inline constexpr std::size_t kMaxDifferenceSide = 1'000;

// AppendRowsRequest: rows and values (rows x columns) of one batch.
inline constexpr std::size_t kMaxAppendRows = 100'000;
inline constexpr std::size_t kMaxAppendValues = 4'000'000;
// CreateLiveRequest.late_window_s: the default and the most.
inline constexpr double kDefaultLateWindowS = 60;
inline constexpr double kMaxLateWindowS = 3600;

// Start times of one sweep: the core's own limit.
inline constexpr std::size_t kMaxSweepDepartures = core::kMaxSweepDepartures;

}  // namespace ts::service
