// The queries as the service runs them, on domain types only (no protobuf): the checked request
// specs that convert_queries.h builds from the wire, and the calls into ts::core that answer them.
// The answers are the core's own (core/queries.h), so a reply equals what the CLI's local mode
// computes for the same question. A core error becomes a Status naming the request field it
// concerns.
//
// Pure functions, thread-safe (the FieldModel is only read).
#pragma once

#include <string_view>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/field_model.h"
#include "ts/core/interpolation.h"
#include "ts/core/queries.h"
#include "ts/status.h"

namespace ts::service {

struct ProbeSpec {
  double time_s = 0;                // s, finite
  std::vector<core::Field> fields;  // at least one
  std::vector<core::Vec3> points;   // 1 .. kMaxProbePoints, inside the tunnel
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
};

struct VisibilitySpec {
  double time_s = 0;
  core::Vec3 from;       // inside the tunnel
  core::Vec3 direction;  // finite, non-zero
  core::VisibilityOptions options;
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
};

struct DoseSpec {
  core::DoseQuery query;  // 1 .. kMaxRouteWaypoints waypoints, each inside the tunnel; max_steps = kMaxRouteSteps
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
};

struct SweepSpec {
  DoseSpec walk;                             // with a speed
  double from_s = 0, to_s = 0, every_s = 0;  // at most kMaxSweepDepartures starts
  std::size_t max_total_steps = core::kMaxSweepSteps;  // all departures' sub-steps together
};

// A probe's values and where each field's come from at its time.
struct ProbeAnswer {
  core::PointValues values;
  std::vector<core::FieldSource> sources;  // one per field
};

Result<ProbeAnswer> RunProbe(const core::FieldModel& model, const ProbeSpec& spec);
Result<core::VisibilityAnswer> RunVisibility(const core::FieldModel& model, const VisibilitySpec& spec);
Result<core::DoseAnswer> RunDose(const core::FieldModel& model, const DoseSpec& spec);
Result<core::SweepAnswer> RunSweep(const core::FieldModel& model, const SweepSpec& spec);

// The sensor `id` of `experiment`: kNotFound (field "sensor_id") naming it otherwise.
Result<const core::Sensor*> FindSensor(const core::Experiment& experiment, std::string_view id);

// The request field a core error concerns: its own field() when the core set one (query_checks.h),
// else read from the name the core puts before its message ("t: ...", "step_m: ..."); `fallback`
// when it names none.
Status FromCoreError(const Status& status, std::string_view fallback);

}  // namespace ts::service
