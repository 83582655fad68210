#include "ts/core/route_dose.h"

#include <algorithm>
#include <cmath>

#include "ts/core/query_checks.h"

namespace ts::core {
namespace {

double Distance(const Vec3& a, const Vec3& b) { return std::hypot(b.x - a.x, b.y - a.y, b.z - a.z); }
Vec3 Lerp(const Vec3& a, const Vec3& b, double w) {
  return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.z + w * (b.z - a.z)};
}

Exposure ToExposure(const Conditions& c) { return {c.co_ppm, c.co2_pct, c.o2_pct, c.temperature_c}; }

// Where the accumulated dose first reaches `level` inside the step from a to b (linear in between).
std::optional<DoseCrossing> Crossing(const DoseStep& a, const DoseStep& b, double level) {
  const double fa = a.dose.fed(), fb = b.dose.fed();
  if (!(fa < level && fb >= level)) return std::nullopt;
  const double w = fb > fa ? (level - fa) / (fb - fa) : 1.0;
  return DoseCrossing{a.at.time_s + w * (b.at.time_s - a.at.time_s), Lerp(a.at.position, b.at.position, w)};
}

}  // namespace

Result<std::vector<TimedPoint>> PlanWalk(const WalkPlan& plan) {
  const auto& w = plan.waypoints;
  TS_RETURN_IF_ERROR(CheckSpeed(plan.speed_m_s));
  TS_RETURN_IF_ERROR(CheckWaypoints(w, plan.speed_m_s));
  if (!(plan.max_step_s > 0) || !(plan.max_step_m > 0)) return Status::InvalidArgument("step: must be positive");
  TS_RETURN_IF_ERROR(CheckTime(plan.start_time_s, "start_time_s"));
  std::vector<double> times(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (plan.speed_m_s) {
      times[i] = i == 0 ? plan.start_time_s : times[i - 1] + Distance(w[i - 1].position, w[i].position) / *plan.speed_m_s;
    } else {
      times[i] = *w[i].time_s;
      if (i > 0 && times[i] < times[i - 1])
        return Status::InvalidArgument("route: the time of waypoint " + std::to_string(i + 1) + " goes backwards",
                                       "waypoints");
    }
  }
  std::vector<TimedPoint> out{{times[0], w[0].position}};
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double dt = times[i] - times[i - 1];
    const double dl = Distance(w[i - 1].position, w[i].position);
    const double pieces = std::ceil(std::max(dt / plan.max_step_s, dl / plan.max_step_m));
    if (pieces + static_cast<double>(out.size()) > static_cast<double>(plan.max_steps))
      return Status::ResourceExhausted(
          "route: more than " + std::to_string(plan.max_steps) + " sub-steps; shorten the route or lengthen the step",
          "waypoints");
    const auto n = static_cast<std::size_t>(std::max(1.0, pieces));
    if (dt == 0 && dl == 0) continue;  // a revisited point adds nothing
    for (std::size_t k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(n);
      out.push_back({times[i - 1] + f * dt, Lerp(w[i - 1].position, w[i].position, f)});
    }
  }
  return out;
}

RouteDose IntegrateDose(std::span<const TimedPoint> walk, const ConditionsAt& conditions, const DoseOptions& options,
                        DoseRule rule, double time_scale) {
  std::vector<Conditions> known;
  known.reserve(walk.size());
  for (const auto& p : walk) known.push_back(conditions(p.time_s, p.position));
  return IntegrateDose(walk, known, options, rule, time_scale);
}

RouteDose IntegrateDose(std::span<const TimedPoint> walk, std::span<const Conditions> conditions,
                        const DoseOptions& options, DoseRule rule, double time_scale) {
  RouteDose out;
  DoseAccumulator acc;
  DoseRates previous{};
  for (std::size_t i = 0; i < walk.size(); ++i) {
    DoseStep step{walk[i], conditions[i], {}};
    const DoseRates rates = RatesPerMinute(ToExposure(step.conditions), options);
    if (i > 0) {
      const double dt_min = std::max(0.0, walk[i].time_s - walk[i - 1].time_s) * time_scale / 60.0;
      if (rule == DoseRule::kTrapezoid)
        acc.AddTrapezoid(previous, rates, dt_min);
      else
        acc.AddConstant(rates, dt_min);
    }
    previous = rates;
    step.dose = acc.totals();
    if (!out.steps.empty()) {
      if (!out.fed_0_3) out.fed_0_3 = Crossing(out.steps.back(), step, 0.3);
      if (!out.fed_1) out.fed_1 = Crossing(out.steps.back(), step, 1.0);
    }
    out.steps.push_back(step);
  }
  out.total = acc.totals();
  return out;
}

}  // namespace ts::core
