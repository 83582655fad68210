// The incapacitation dose collected along an escape route (physics.md 1, decision 2): a polyline of
// waypoints walked at a speed (or at given times), the conditions sampled along the walk, the three
// Purser factors accumulated separately, and the times and places where the dose reaches 0.3 and 1.
//
// The walk is cut into sub-steps no longer than `max_step_s` and `max_step_m`, so that the trapezoid
// rule follows both the data's sampling interval and the grid the conditions are interpolated on.
// The seed's rule (right-endpoint sum over the given sample times) is kept for reproduction.
// Pure and thread-safe (the conditions callback must be too, if shared).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "ts/core/dose.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::core {

struct Waypoint {
  Vec3 position;
  std::optional<double> time_s;  // experiment time at this waypoint, when the route gives times
};

struct WalkPlan {
  std::span<const Waypoint> waypoints;
  std::optional<double> speed_m_s;  // walk at this speed from `start_time_s`; else use the waypoints' times
  double start_time_s = 0;
  double max_step_s = 1.0;          // sub-step limits of the trapezoid rule
  double max_step_m = 0.5;
  std::size_t max_steps = 2'000'000;  // refuse absurd walks instead of exhausting memory
};

struct TimedPoint {
  double time_s;
  Vec3 position;
};

// The sub-steps of the walk, first waypoint first. Errors (kInvalidArgument, naming the field):
// no waypoints, a non-positive speed, missing or decreasing times without a speed, non-finite values,
// more than max_steps sub-steps. A single waypoint with a speed is a stand-still of zero length.
Result<std::vector<TimedPoint>> PlanWalk(const WalkPlan& plan);

struct Conditions {
  double temperature_c = 20;
  double o2_pct = 20.9;
  double co_ppm = 0;
  double co2_pct = 0.04;
  double optical_density_per_m = 0;
  double visibility_m = 30;
};
using ConditionsAt = std::function<Conditions(double time_s, const Vec3& position)>;

enum class DoseRule {
  kTrapezoid,     // trapezoids of the rate over every sub-step (the default)
  kSeedSamples,   // the seed's eqs 5-7: each point's rate over the interval ending there
};

struct DoseStep {
  TimedPoint at;
  Conditions conditions;
  DoseTotals dose;  // accumulated up to here
};

struct DoseCrossing {
  double time_s;
  Vec3 position;
};

struct RouteDose {
  std::vector<DoseStep> steps;
  DoseTotals total;
  std::optional<DoseCrossing> fed_0_3, fed_1;
};

// Integrates the dose along `walk`. `time_scale` multiplies elapsed experiment time before it enters
// the dose (sqrt of the scale factor for a model-scale experiment, 1 at full scale).
RouteDose IntegrateDose(std::span<const TimedPoint> walk, const ConditionsAt& conditions, const DoseOptions& options,
                        DoseRule rule = DoseRule::kTrapezoid, double time_scale = 1.0);
// The same with the conditions already known at every point. REQUIRES: one per point of `walk`.
RouteDose IntegrateDose(std::span<const TimedPoint> walk, std::span<const Conditions> conditions,
                        const DoseOptions& options, DoseRule rule = DoseRule::kTrapezoid, double time_scale = 1.0);

}  // namespace ts::core
