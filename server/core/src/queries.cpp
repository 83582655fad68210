#include "ts/core/queries.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ts/checkpoint.h"
#include "ts/core/query_checks.h"

namespace ts::core {
namespace {

Vec3 Add(const Vec3& a, const Vec3& b, double s) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }

// The grid of the extinction field a ray needs: the box around its path, nothing else.
GridSpec RayGrid(const Tunnel& tunnel, const Vec3& from, const Vec3& unit, double length, double h) {
  const Vec3 to = Add(from, unit, length);
  const Vec3 lo{std::max(0.0, std::min(from.x, to.x) - h), std::max(-tunnel.width_m / 2, std::min(from.y, to.y) - h),
                std::max(0.0, std::min(from.z, to.z) - h)};
  const Vec3 hi{std::min(tunnel.length_m, std::max(from.x, to.x) + h),
                std::min(tunnel.width_m / 2, std::max(from.y, to.y) + h),
                std::min(tunnel.height_m, std::max(from.z, to.z) + h)};
  auto points = [h](double a, double b) { return std::max(2, static_cast<int>(std::ceil((b - a) / h)) + 1); };
  return GridSpec::Spanning(lo, hi, points(lo.x, hi.x), points(lo.y, hi.y), points(lo.z, hi.z));
}

}  // namespace

Scaling ScalingOf(const ExperimentInfo& info) {
  if (info.scale != "model" || !(info.scale_factor > 0)) return {};
  return {info.scale_factor, std::sqrt(info.scale_factor)};
}

Result<VisibilityAnswer> QueryVisibility(const FieldModel& model, double t_s, const Vec3& from, const Vec3& direction,
                                         const VisibilityOptions& options) {
  const ExperimentInfo& info = model.experiment().info;
  const Scaling scale = ScalingOf(info);
  TS_RETURN_IF_ERROR(CheckDirection(direction));
  TS_RETURN_IF_ERROR(CheckInside(info.tunnel, from, kEyeToleranceM, "from point", "from_m"));
  const double len = std::sqrt(direction.x * direction.x + direction.y * direction.y + direction.z * direction.z);
  const Vec3 unit{direction.x / len, direction.y / len, direction.z / len};
  // In model units: sight ends where scale * integral K ds = C, capped at the full-scale cap.
  RayQuery ray{from, unit, info.thresholds.visibility_factor / scale.length,
               info.thresholds.max_visibility_m / scale.length};
  const double h = options.grid_spacing_m > 0 ? options.grid_spacing_m
                                              : std::min(info.tunnel.width_m, info.tunnel.height_m) / 32.0;
  const Field k[] = {Field::kExtinction};
  auto field = model.OnGrid(t_s, k, RayGrid(info.tunnel, from, unit, ray.max_distance_m, h));
  if (!field.ok()) return field.status();
  auto traced = options.fixed_step_m > 0
                    ? TraceVisibilityFixedStep(field->fields[0], info.tunnel, ray, options.fixed_step_m)
                    : TraceVisibilityExact(field->fields[0], info.tunnel, ray);
  if (!traced.ok()) return traced.status();
  VisibilityAnswer answer{*traced, !scale.full_scale()};
  answer.ray.distance_m *= scale.length;
  answer.ray.optical_depth *= scale.length;
  return answer;
}

namespace {

// The walk of `q`'s route, its waypoints checked to be inside the tunnel (PlanWalk checks the rest).
Result<std::vector<TimedPoint>> PlanQueryWalk(const ExperimentInfo& info, const DoseQuery& q) {
  TS_RETURN_IF_ERROR(CheckRouteInside(info.tunnel, q.route));
  const double step_m = q.max_step_m > 0 ? q.max_step_m : std::min(info.tunnel.width_m, info.tunnel.height_m) / 16.0;
  return PlanWalk({q.route, q.speed_m_s, q.start_time_s, q.max_step_s, step_m, q.max_steps});
}

}  // namespace

Result<DoseAnswer> QueryRouteDose(const FieldModel& model, const DoseQuery& q) {
  const ExperimentInfo& info = model.experiment().info;
  auto walk = PlanQueryWalk(info, q);
  if (!walk.ok()) return walk.status();
  const Scaling scale = ScalingOf(info);
  if (!q.band) {
    const std::vector<Conditions> conditions = model.ConditionsAlong(*walk);
    // A walk stopped half way holds ambient conditions beyond the stop: never an answer.
    if (!Checkpoint()) return Cancelled();
    return DoseAnswer{IntegrateDose(*walk, conditions, q.dose, q.rule, scale.time), scale.full_scale(), std::nullopt};
  }
  TS_RETURN_IF_ERROR(CheckBandSigmas(q.band_sigmas));
  const FieldModel::ConditionsBand conditions = model.BandAlong(*walk, q.band_sigmas);
  if (!Checkpoint()) return Cancelled();
  DoseAnswer answer{IntegrateDose(*walk, conditions.expected, q.dose, q.rule, scale.time), scale.full_scale(),
                    DoseBand{}};
  const RouteDose low = IntegrateDose(*walk, conditions.low, q.dose, q.rule, scale.time);
  const RouteDose high = IntegrateDose(*walk, conditions.high, q.dose, q.rule, scale.time);
  answer.band = DoseBand{q.band_sigmas, low.total, high.total, high.fed_0_3, high.fed_1, low.fed_0_3, low.fed_1};
  return answer;
}

Result<SweepAnswer> QuerySweep(const FieldModel& model, const DoseQuery& query, double from_s, double to_s,
                               double every_s, std::size_t max_total_steps) {
  TS_RETURN_IF_ERROR(CheckSweepTimes(from_s, to_s, every_s));
  const double departures = SweepDepartures(from_s, to_s, every_s);
  const auto count = static_cast<std::size_t>(departures);
  SweepAnswer answer;
  bool still_safe = true, still_safe_high = true;
  DoseQuery q = query;
  {
    // Every departure walks the same route at the same speed, so as many sub-steps as the first.
    auto first = PlanQueryWalk(model.experiment().info, q);
    if (!first.ok()) return first.status();
    // A departure with a band walks three times (expected, low and high).
    const double total = departures * static_cast<double>(first->size()) * (q.band ? 3.0 : 1.0);
    if (total > static_cast<double>(max_total_steps)) {
      return Status::ResourceExhausted("every: " + std::to_string(count) + " departures of " +
                                           std::to_string(first->size()) + " sub-steps each exceed " + "the limit of " +
                                           std::to_string(max_total_steps) +
                                           " sub-steps in one sweep: depart less often or walk a shorter route",
                                       "every_s");
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    // The last start is to_s itself when it is one: a rounding above it does not drop it.
    const double start = std::min(to_s, from_s + static_cast<double>(i) * every_s);
    if (!Checkpoint()) return Cancelled();
    q.start_time_s = start;
    auto dose = QueryRouteDose(model, q);
    if (!dose.ok()) return dose.status();
    Departure d{start, {}, {}, {}, {}};
    if (dose->dose.fed_0_3) d.t_fed_0_3_s = dose->dose.fed_0_3->time_s;
    if (dose->dose.fed_1) d.t_fed_1_s = dose->dose.fed_1->time_s;
    still_safe = still_safe && !d.t_fed_0_3_s;
    if (still_safe) answer.latest_safe_start_s = start;
    if (dose->band) {
      if (dose->band->earliest_fed_0_3) d.earliest_t_fed_0_3_s = dose->band->earliest_fed_0_3->time_s;
      if (dose->band->earliest_fed_1) d.earliest_t_fed_1_s = dose->band->earliest_fed_1->time_s;
      still_safe_high = still_safe_high && !d.earliest_t_fed_0_3_s;
      if (still_safe_high) answer.latest_safe_start_high_s = start;
      answer.band = true;
    }
    answer.full_scale_time = dose->full_scale_time;
    answer.departures.push_back(d);
  }
  return answer;
}

}  // namespace ts::core
