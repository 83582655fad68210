#include "analysis_bench.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ts/core/analysis.h"
#include "ts/core/field_model.h"

namespace ts::bench {
namespace {

// The temperature 50 C front under the ceiling (0.9 H, the CLI's default) every 10 s.
core::FrontQuery Front(const core::Experiment& e, int nx) {
  core::FrontQuery q;
  q.field = core::AnalysisField{core::Field::kTemperature};
  q.level = 50;
  q.z_m = 0.9 * e.info.tunnel.height_m;
  for (int i = 0; i < nx; ++i) q.x_m.push_back(e.info.tunnel.length_m * i / (nx - 1));
  const core::Range span = core::RecordSpan(e);
  for (double t = span.min; t <= span.max; t += 10) q.times_s.push_back(t);
  return q;
}

std::string Speed(const std::optional<double>& v) { return v ? Num(*v) : "nan"; }

}  // namespace

Status RunAnalysis(const core::Experiment& memorial, const TimingBudget& budget, const AnalysisTables& tables) {
  auto model = core::FieldModel::Create(memorial);
  if (!model.ok()) return model.status();
  auto reference = core::QueryFront(*model, Front(memorial, 4000));
  if (!reference.ok()) return reference.status();
  for (int nx : {28, 55, 109, 217, 434, 868, 1736, 4000}) {
    const core::FrontQuery q = Front(memorial, nx);
    Result<core::FrontResult> result = Status::Internal("unset");
    const Timing t = TimeIt([&] { result = core::QueryFront(*model, q); }, budget);
    if (!result.ok()) return result.status();
    double sum_sq = 0, worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < q.times_s.size(); ++i) {
      const auto& a = result->front.fronts[i];
      const auto& r = reference->front.fronts[i];
      for (auto [x, ref] : {std::pair{a.upstream_x_m, r.upstream_x_m}, std::pair{a.downstream_x_m, r.downstream_x_m}}) {
        if (!x || !ref) continue;
        const double e = std::abs(*x - *ref);
        sum_sq += e * e, worst = std::max(worst, e), ++n;
      }
    }
    tables.front->Row({std::to_string(nx), std::to_string(q.times_s.size()), Num(t.median_s * 1e3),
                       Num(t.min_s * 1e3), std::to_string(t.repeats), Num(n ? std::sqrt(sum_sq / n) : 0), Num(worst),
                       std::to_string(n), Speed(result->front.downstream_speed_m_s),
                       Speed(result->front.upstream_speed_m_s)});
  }
  // A point above the fire and one in the back-layering, every second of the record.
  const std::vector<core::Vec3> points{{616, 0, 7}, {560, 0, 6}};
  const core::Range span = core::RecordSpan(memorial);
  std::vector<double> times;
  for (double t = span.min; t <= span.max; t += 1) times.push_back(t);
  const core::AnalysisField fields[] = {core::AnalysisField{core::Field::kTemperature}};
  Result<std::vector<std::vector<float>>> blended = Status::Internal("unset");
  const Timing at_each = TimeIt([&] { blended = core::PointHistories(*model, fields, points, times); }, budget);
  if (!blended.ok()) return blended.status();
  std::vector<float> fitted;
  const core::Field temperature[] = {core::Field::kTemperature};
  const Timing at = TimeIt(
      [&] {
        fitted.clear();
        for (const core::Vec3& p : points)
          for (double t : times) fitted.push_back(static_cast<float>((*model->At(t, temperature, {&p, 1}))[0][0]));
      },
      budget);
  double sum_sq = 0, worst = 0;
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const double e = std::abs(static_cast<double>((*blended)[0][i]) - fitted[i]);
    sum_sq += e * e, worst = std::max(worst, e);
  }
  tables.history->Row({"at-each (blended between knots)", std::to_string(fitted.size()), Num(at_each.median_s * 1e3),
                       Num(at_each.min_s * 1e3), std::to_string(at_each.repeats), Num(std::sqrt(sum_sq / fitted.size())),
                       Num(worst)});
  tables.history->Row({"at (fitted at each instant)", std::to_string(fitted.size()), Num(at.median_s * 1e3),
                       Num(at.min_s * 1e3), std::to_string(at.repeats), "0", "0"});
  return Status::Ok();
}

}  // namespace ts::bench
