// The questions scripts and engineers ask of an experiment, answered from a FieldModel: visibility
// along a sight line, the dose along an escape route, and the departure-time sweep. The CLI (local
// mode) and the server both call these, so both give the same answer to the same question.
//
// Model scale (physics.md decision 6): for an experiment at 1:N, positions and times stay in model
// units, but the dose is integrated over full-scale time (t * sqrt(N)) and visibility is reported in
// full-scale metres; every answer says whether it was scaled.
// Pure and thread-safe (the FieldModel is only read).
#pragma once

#include <optional>
#include <vector>

#include "ts/core/field_model.h"
#include "ts/core/query_checks.h"
#include "ts/core/route_dose.h"
#include "ts/core/visibility_ray.h"
#include "ts/status.h"

namespace ts::core {

struct Scaling {
  double length = 1;  // full-scale metres per model metre (N)
  double time = 1;    // full-scale seconds per model second (sqrt N)
  bool full_scale() const { return length == 1; }
};
Scaling ScalingOf(const ExperimentInfo& info);

struct VisibilityOptions {
  double grid_spacing_m = 0;  // spacing of the extinction field along the ray; 0: min(width, height) / 32
  double fixed_step_m = 0;    // > 0: integrate with fixed steps of this length instead of exactly
};

struct VisibilityAnswer {
  RayResult ray;             // distance_m and optical_depth in full-scale units; end in the tunnel's coordinates
  bool scaled_to_full = false;  // true for a model-scale experiment
};

// From `from` looking along `direction` at time `t_s`. Errors: a zero direction, a point outside the
// tunnel, no live temperature sensor at t.
Result<VisibilityAnswer> QueryVisibility(const FieldModel& model, double t_s, const Vec3& from, const Vec3& direction,
                                         const VisibilityOptions& options = {});

struct DoseQuery {
  std::vector<Waypoint> route;
  std::optional<double> speed_m_s;  // with a speed the walk leaves the first waypoint at start_time_s
  double start_time_s = 0;
  DoseOptions dose;
  DoseRule rule = DoseRule::kTrapezoid;
  double max_step_s = 1.0;  // sub-steps no longer than this ...
  double max_step_m = 0;    // ... nor this (0: min(width, height) / 16)
  std::size_t max_steps = 200'000;
  // Also integrate the dose with every input moved by band_sigmas of its error estimate towards
  // the unsafe and the safe side (FieldModel::BandAlong; docs/science.md, "Error estimates").
  bool band = false;
  double band_sigmas = 1.0;
};

// The dose under the error estimates: high with every input on the unsafe side, low on the safe
// side. The earliest crossings are the high walk's, the latest the low walk's.
struct DoseBand {
  double sigmas = 1.0;
  DoseTotals low, high;
  std::optional<DoseCrossing> earliest_fed_0_3, earliest_fed_1;  // FED 0.3 and 1.0 may be reached here
  std::optional<DoseCrossing> latest_fed_0_3, latest_fed_1;      // ... and are reached by here
};

struct DoseAnswer {
  RouteDose dose;
  bool full_scale_time = true;  // false when a model-scale walk was integrated over scaled time
  std::optional<DoseBand> band;  // when the query asked for it
};

// Errors: an empty route, a waypoint outside the tunnel (naming it), a bad speed or times, a walk of
// more than max_steps sub-steps.
Result<DoseAnswer> QueryRouteDose(const FieldModel& model, const DoseQuery& query);

struct Departure {
  double start_s = 0;
  std::optional<double> t_fed_0_3_s, t_fed_1_s;  // experiment time at which the levels are reached
  // With a band: the earliest times they may be reached (the high walk's).
  std::optional<double> earliest_t_fed_0_3_s, earliest_t_fed_1_s;
};

struct SweepAnswer {
  std::vector<Departure> departures;
  // The last start of the leading run of departures that never reach FED 0.3 (null when the first
  // departure already does): leaving later than this is not safe.
  std::optional<double> latest_safe_start_s;
  // With a band: the same for the high walks (every input at its unsafe side): a departure later
  // than this may not be safe.
  std::optional<double> latest_safe_start_high_s;
  bool band = false;
  bool full_scale_time = true;
};

// The most sub-steps one sweep walks, all departures together (a few seconds of one core): every
// departure walks the same number, so a sweep over this is refused before any walk starts.
inline constexpr std::size_t kMaxSweepSteps = 10'000'000;

// `query` walked from every start in [from_s, to_s] at steps of every_s (at most 10,000 starts and
// max_total_steps sub-steps in all, a banded walk counting three times: kResourceExhausted
// "every: ..." beyond).
Result<SweepAnswer> QuerySweep(const FieldModel& model, const DoseQuery& query, double from_s, double to_s,
                               double every_s, std::size_t max_total_steps = kMaxSweepSteps);

}  // namespace ts::core
