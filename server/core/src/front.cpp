#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "ts/core/analysis.h"

namespace ts::core {
namespace {

// Where the linear piece from (xa, va) to (xb, vb) passes `level` (va reached, vb not).
double Crossing(double xa, double va, double xb, double vb, double level) {
  if (!std::isfinite(va) || !std::isfinite(vb) || va == vb) return xa;
  const double f = std::clamp((level - va) / (vb - va), 0.0, 1.0);
  return xa + f * (xb - xa);
}

// One side's front over time: its distance from the fire at every time (NaN: absent).
struct Advance {
  std::vector<double> t, d;
  // The mean speed of its advance: from its first appearance to the first time it is farthest from
  // the fire (a later retreat, as when the fans reverse, does not count); none when both are one time.
  std::optional<double> Speed() const {
    std::optional<std::size_t> first, far;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(d[i])) continue;
      if (!first) first = i;
      if (!far || d[i] > d[*far]) far = i;
    }
    if (!first || t[*far] <= t[*first]) return std::nullopt;
    return (d[*far] - d[*first]) / (t[*far] - t[*first]);
  }
};

}  // namespace

FrontAnswer FindFront(const FrontLine& line, double level, bool falls, double fire_x_m, bool downstream_positive) {
  const std::size_t nx = line.x_m.size();
  const std::size_t nt = line.times_s.size();
  auto reached = [&](float v) { return std::isfinite(v) && (falls ? v <= level : v >= level); };
  FrontAnswer out;
  Advance up, down;
  for (std::size_t t = 0; t < nt; ++t) {
    const float* row = line.values.data() + t * nx;
    FrontAtTime at{line.times_s[t], std::nullopt, std::nullopt};
    // +x side: the largest reached index beyond the fire; -x side: the smallest before it.
    std::optional<double> plus, minus;
    for (std::size_t i = nx; i-- > 0;) {
      if (line.x_m[i] <= fire_x_m) break;
      if (!reached(row[i])) continue;
      plus = i + 1 < nx ? Crossing(line.x_m[i], row[i], line.x_m[i + 1], row[i + 1], level) : line.x_m[i];
      break;
    }
    for (std::size_t i = 0; i < nx; ++i) {
      if (line.x_m[i] >= fire_x_m) break;
      if (!reached(row[i])) continue;
      minus = i > 0 ? Crossing(line.x_m[i], row[i], line.x_m[i - 1], row[i - 1], level) : line.x_m[i];
      break;
    }
    at.downstream_x_m = downstream_positive ? plus : minus;
    at.upstream_x_m = downstream_positive ? minus : plus;
    constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();
    for (auto [side, x] : {std::pair{&down, at.downstream_x_m}, std::pair{&up, at.upstream_x_m}}) {
      side->t.push_back(at.time_s);
      side->d.push_back(x ? std::abs(*x - fire_x_m) : kAbsent);
    }
    out.fronts.push_back(at);
  }
  for (std::size_t i = 0; i < nx; ++i) {
    FrontArrival arrival{line.x_m[i], std::nullopt};
    for (std::size_t t = 0; t < nt; ++t) {
      const float v = line.values[t * nx + i];
      if (!reached(v)) continue;
      arrival.time_s = t == 0 ? line.times_s[0]
                              : Crossing(line.times_s[t], v, line.times_s[t - 1], line.values[(t - 1) * nx + i], level);
      break;
    }
    out.arrivals.push_back(arrival);
  }
  out.downstream_speed_m_s = down.Speed();
  out.upstream_speed_m_s = up.Speed();
  return out;
}

Result<FrontResult> QueryFront(const FieldModel& model, const FrontQuery& query) {
  FrontResult out;
  out.line.x_m = query.x_m;
  out.line.times_s = query.times_s;
  const std::size_t nx = query.x_m.size();
  std::vector<Vec3> points;
  for (double x : query.x_m) points.push_back({x, query.y_m, query.z_m});
  const AnalysisField fields[] = {query.field};
  auto histories = PointHistories(model, fields, points, query.times_s, query.dose);
  if (!histories.ok()) return histories.status();
  // Point-major to time-major: the x–t image's rows are times.
  const std::vector<float>& by_point = (*histories)[0];
  const std::size_t nt = query.times_s.size();
  out.line.values.resize(nx * nt);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t t = 0; t < nt; ++t) out.line.values[t * nx + i] = by_point[i * nt + t];
  const ExperimentInfo& info = model.experiment().info;
  out.front = FindFront(out.line, query.level, query.field.falls(), info.fire.base_centre.x,
                        info.ventilation.direction != "-x");
  return out;
}

}  // namespace ts::core
