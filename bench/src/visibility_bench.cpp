#include "visibility_bench.h"

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenarios.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"
#include "ts/core/visibility_ray.h"

namespace ts::bench {
namespace {

Result<std::vector<core::RayResult>> TraceAll(const core::ScalarField& k, const core::Tunnel& tunnel,
                                              const std::vector<core::RayQuery>& rays, std::optional<double> step) {
  std::vector<core::RayResult> out;
  out.reserve(rays.size());
  for (const auto& q : rays) {
    auto r = step ? core::TraceVisibilityFixedStep(k, tunnel, q, *step) : core::TraceVisibilityExact(k, tunnel, q);
    if (!r.ok()) return r.status();
    out.push_back(*r);
  }
  return out;
}

std::string Reasons(const std::vector<core::RayResult>& results) {
  std::map<std::string, int> count;
  for (const auto& r : results) ++count[std::string(core::RayEndName(r.reason))];
  std::string s;
  for (const auto& [name, n] : count) s += (s.empty() ? "" : " ") + name + ":" + std::to_string(n);
  return s;
}

std::string Us(double s) { return Num(s * 1e6); }

// "from (x y z) towards (dx dy dz)", without commas (it goes into a CSV cell).
std::string RayName(const core::RayQuery& q) {
  auto v = [](const core::Vec3& p) { return "(" + Num(p.x) + " " + Num(p.y) + " " + Num(p.z) + ")"; };
  return "from " + v(q.origin) + " towards " + v(q.direction);
}

}  // namespace

Status RunVisibility(const core::Experiment& memorial, const TimingBudget& budget, const VisibilityTables& tables) {
  auto model = core::FieldModel::Create(memorial);
  if (!model.ok()) return model.status();
  auto k = MemorialExtinction(*model, kVisibilityTime);
  if (!k.ok()) return k.status();
  const core::Tunnel& tunnel = memorial.info.tunnel;
  const auto rays = MemorialRays(memorial);
  auto exact = TraceAll(*k, tunnel, rays, std::nullopt);
  if (!exact.ok()) return exact.status();
  const double n = static_cast<double>(rays.size());
  {
    const Timing t = TimeIt([&] { (void)TraceAll(*k, tunnel, rays, std::nullopt); }, budget);
    tables.rays->Row({"exact", "0", std::to_string(rays.size()), Us(t.median_s / n), Us(t.min_s / n),
                      std::to_string(t.repeats), "0", "0", Reasons(*exact), "", "nan", "nan", "0"});
  }
  for (double step : {1.0, 0.5, 0.25, 0.1, 0.05}) {
    auto fixed = TraceAll(*k, tunnel, rays, step);
    if (!fixed.ok()) return fixed.status();
    double sum_sq = 0, worst = 0;
    std::size_t worst_ray = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const double e = std::abs((*fixed)[i].distance_m - (*exact)[i].distance_m);
      sum_sq += e * e;
      if (e > worst) {
        worst = e;
        worst_ray = i;
      }
    }
    // A threshold crossing that lands exactly on a step boundary means the linear crossing within
    // the step was not found (the reader wants to know whether the error is the step or a defect).
    const core::RayResult& w = (*fixed)[worst_ray];
    const double steps_taken = w.distance_m / step;
    const bool on_boundary = w.reason == core::RayEnd::kThreshold && worst > 0.01 * step &&
                             std::abs(steps_taken - std::round(steps_taken)) < 1e-9 * std::max(1.0, steps_taken);
    const Timing t = TimeIt([&] { (void)TraceAll(*k, tunnel, rays, step); }, budget);
    tables.rays->Row({"fixed", Num(step), std::to_string(rays.size()), Us(t.median_s / n), Us(t.min_s / n),
                      std::to_string(t.repeats), Num(std::sqrt(sum_sq / n)), Num(worst), Reasons(*fixed),
                      RayName(rays[worst_ray]), Num((*exact)[worst_ray].distance_m), Num(w.distance_m),
                      on_boundary ? "1" : "0"});
  }
  // One ray through ~200 cells, many times over: the per-ray cost the target is about.
  int cells = 0;
  const core::RayQuery long_ray = RayThroughCells(*k, 200, &cells);
  constexpr int kBatch = 1000;
  auto batch = [&](std::optional<double> step) {
    for (int i = 0; i < kBatch; ++i) {
      auto r = step ? core::TraceVisibilityFixedStep(*k, tunnel, long_ray, *step)
                    : core::TraceVisibilityExact(*k, tunnel, long_ray);
      if (!r.ok()) return r.status();
    }
    return Status::Ok();
  };
  TS_RETURN_IF_ERROR(batch(std::nullopt));
  for (std::optional<double> step : {std::optional<double>{}, std::optional<double>{0.25}}) {
    const Timing t = TimeIt([&] { (void)batch(step); }, budget);
    tables.single->Row({"ray-200-cells", step ? "fixed" : "exact", step ? Num(*step) : "0", std::to_string(cells),
                        Us(t.median_s / kBatch), Us(t.min_s / kBatch), std::to_string(t.repeats)});
  }
  // The whole query as the CLI and the server run it: the extinction on the box around the ray, then the trace.
  const core::Vec3 from{640, 0, 1.6};
  for (const core::Vec3& dir : {core::Vec3{1, 0, 0}, core::Vec3{1, 0.2, 0.05}}) {
    Status failed;
    const Timing t = TimeIt(
        [&] {
          auto a = core::QueryVisibility(*model, kVisibilityTime, from, dir);
          if (!a.ok()) failed = a.status();
        },
        budget);
    TS_RETURN_IF_ERROR(failed);
    tables.single->Row({dir.y == 0 ? "query-along-x" : "query-oblique", "exact", "0", "0", Us(t.median_s),
                        Us(t.min_s), std::to_string(t.repeats)});
  }
  return Status::Ok();
}

}  // namespace ts::bench
