#include "route_dose_bench.h"

#include <cmath>
#include <optional>
#include <string>

#include "scenarios.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"

namespace ts::bench {
namespace {

// Escaping north through the smoke the reversed fans (from 1568 s) drive north: from x = 560 m to
// the north portal at 1 m/s, leaving at 1800 s, at head height.
core::DoseQuery SmokeRoute(double max_step_s, core::DoseRule rule) {
  core::DoseQuery q;
  q.route = {{{560, 0, 1.6}, {}}, {{20, 0, 1.6}, {}}};
  q.speed_m_s = 1.0;
  q.start_time_s = 1800;
  q.max_step_s = max_step_s;
  q.max_step_m = 1e9;  // the sub-step is set by time alone, so the study isolates it
  q.rule = rule;
  return q;
}

std::string OptionalNum(const std::optional<core::DoseCrossing>& c) { return c ? Num(c->time_s) : "nan"; }
std::string CrossingError(const std::optional<core::DoseCrossing>& c, const std::optional<core::DoseCrossing>& ref) {
  return c && ref ? Num(std::abs(c->time_s - ref->time_s)) : "nan";
}

}  // namespace

Status RunRouteDose(const core::Experiment& memorial, const TimingBudget& budget, const RouteDoseTables& tables) {
  auto model = core::FieldModel::Create(memorial);
  if (!model.ok()) return model.status();
  auto reference = core::QueryRouteDose(*model, SmokeRoute(0.05, core::DoseRule::kTrapezoid));
  if (!reference.ok()) return reference.status();
  const auto& ref = reference->dose;
  tables.steps->Row({"reference-trapezoid", "0.05", std::to_string(ref.steps.size()), "nan", "nan", "0",
                     Num(ref.total.fed()), "0", OptionalNum(ref.fed_0_3), "0", OptionalNum(ref.fed_1), "0"});
  for (core::DoseRule rule : {core::DoseRule::kTrapezoid, core::DoseRule::kSeedSamples}) {
    for (double step : {4.0, 2.0, 1.0, 0.5, 0.25}) {
      const auto q = SmokeRoute(step, rule);
      Result<core::DoseAnswer> answer = Status::Internal("unset");
      const Timing t = TimeIt([&] { answer = core::QueryRouteDose(*model, q); }, budget);
      if (!answer.ok()) return answer.status();
      const auto& d = answer->dose;
      const double rel = std::abs(d.total.fed() - ref.total.fed()) / ref.total.fed();
      tables.steps->Row({rule == core::DoseRule::kTrapezoid ? "trapezoid" : "seed-samples", Num(step),
                         std::to_string(d.steps.size()), Num(t.median_s * 1e3), Num(t.min_s * 1e3),
                         std::to_string(t.repeats), Num(d.total.fed()), Num(rel), OptionalNum(d.fed_0_3),
                         CrossingError(d.fed_0_3, ref.fed_0_3), OptionalNum(d.fed_1), CrossingError(d.fed_1, ref.fed_1)});
    }
  }
  // The 1 km route of the target, then the same walk split into its parts.
  const core::DoseQuery route = Route1km();
  Result<core::DoseAnswer> answer = Status::Internal("unset");
  const Timing whole = TimeIt([&] { answer = core::QueryRouteDose(*model, route); }, budget);
  if (!answer.ok()) return answer.status();
  const std::string steps = std::to_string(answer->dose.steps.size());
  auto row = [&](const std::string& what, const std::string& n, const Timing& t) {
    tables.route_1km->Row(
        {what, n, Num(t.median_s * 1e3), Num(t.min_s * 1e3), Num(t.wall_median_s * 1e3), std::to_string(t.repeats)});
  };
  row("query", steps, whole);
  auto walk = core::PlanWalk({route.route, route.speed_m_s, route.start_time_s, route.max_step_s, route.max_step_m,
                              route.max_steps});
  if (!walk.ok()) return walk.status();
  row("plan-walk", steps, TimeIt([&] { (void)core::PlanWalk({route.route, route.speed_m_s, route.start_time_s,
                                                                route.max_step_s, route.max_step_m, route.max_steps}); },
                                 budget));
  double sink = 0;
  row("conditions-along-walk", steps, TimeIt([&] { sink += model->ConditionsAlong(*walk).back().temperature_c; }, budget));
  // For comparison: one ConditionsAt per point (the live samples and the interpolant rebuilt each time).
  row("conditions-at-each-point", steps, TimeIt([&] {
        for (const auto& p : *walk) sink += model->ConditionsAt(p.time_s, p.position).temperature_c;
      }, budget));
  const std::vector<core::Conditions> conditions = model->ConditionsAlong(*walk);
  row("accumulate-only", steps, TimeIt([&] {
        sink += core::IntegrateDose(*walk, conditions, route.dose, route.rule, 1.0).total.fed();
      }, budget));
  core::DoseQuery default_steps = route;
  default_steps.max_step_m = 0;  // the query's default: also no longer than min(width, height) / 16
  Result<core::DoseAnswer> dflt = Status::Internal("unset");
  const Timing t_default = TimeIt([&] { dflt = core::QueryRouteDose(*model, default_steps); }, budget);
  if (!dflt.ok()) return dflt.status();
  row("query-default-step-length", std::to_string(dflt->dose.steps.size()), t_default);
  if (std::isnan(sink)) return Status::Internal("route dose bench: NaN reached the checksum");
  return Status::Ok();
}

}  // namespace ts::bench
