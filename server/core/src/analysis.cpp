#include "ts/core/analysis.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ts/checkpoint.h"
#include "ts/core/queries.h"
#include "ts/core/route_dose.h"

namespace ts::core {
namespace {

constexpr std::string_view kFedName = "fed";

// The standing dose is integrated in sub-steps no longer than this (as a walk's: DoseQuery's
// max_step_s), whatever the times asked, so that a coarse --every does not coarsen the dose.
constexpr double kMaxDoseStepS = 1.0;

// Pairs of one call: the models prepare each data knot once per call, whatever the points (one
// call per point prepared every knot again for each: 135 points of an FDS lattice took 7 s), and a
// block this size keeps the pairs' memory bounded (about 32 MB).
constexpr std::size_t kPairsPerBlock = std::size_t{1} << 20;

// The standing walk of one point: `times` with sub-steps no longer than kMaxDoseStepS between
// them; `asked` gets the walk's index of each asked time.
void StandingWalk(const Vec3& point, std::span<const double> times, std::vector<TimedPoint>& walk,
                  std::vector<std::size_t>& asked) {
  for (std::size_t t = 0; t < times.size(); ++t) {
    if (t > 0) {
      const double gap = times[t] - times[t - 1];
      const int pieces = static_cast<int>(std::ceil(gap / kMaxDoseStepS));
      for (int k = 1; k < pieces; ++k) walk.push_back({times[t - 1] + gap * k / pieces, point});
    }
    asked.push_back(walk.size());
    walk.push_back({times[t], point});
  }
}

// FED at `times` for a person standing at each of `points` from times.front(): out[p][t].
std::vector<std::vector<double>> StandingFed(const FieldModel& model, std::span<const Vec3> points,
                                             std::span<const double> times, const DoseOptions& dose,
                                             double time_scale) {
  std::vector<TimedPoint> walks;
  std::vector<std::size_t> starts, asked;
  for (const Vec3& p : points) {
    starts.push_back(walks.size());
    StandingWalk(p, times, walks, asked);
  }
  starts.push_back(walks.size());
  const std::vector<Conditions> conditions = model.ConditionsAlong(walks);
  std::vector<std::vector<double>> out(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::span<const TimedPoint> walk(walks.data() + starts[p], starts[p + 1] - starts[p]);
    const std::span<const Conditions> along(conditions.data() + starts[p], walk.size());
    const RouteDose integrated = IntegrateDose(walk, along, dose, DoseRule::kTrapezoid, time_scale);
    for (std::size_t t = 0; t < times.size(); ++t)
      out[p].push_back(integrated.steps[asked[p * times.size() + t] - starts[p]].dose.fed());
  }
  return out;
}

}  // namespace

std::string_view AnalysisField::name() const { return field ? FieldName(*field) : kFedName; }
std::string_view AnalysisField::unit() const { return field ? FieldUnit(*field) : std::string_view(); }
bool AnalysisField::falls() const { return field == Field::kVisibility || field == Field::kO2; }

Result<AnalysisField> ParseAnalysisField(std::string_view name, std::string_view request_field) {
  if (name == kFedName) return AnalysisField{};
  auto field = ParseField(name);
  if (!field.ok() || IsErrorField(*field)) {
    return Status::InvalidArgument(
        "unknown field '" + std::string(name) +
            "' (known: temperature, optical_density, extinction, visibility, o2, co, co2, fed)",
        std::string(request_field));
  }
  return AnalysisField{*field};
}

Result<std::vector<std::vector<float>>> PointHistories(const FieldModel& model, std::span<const AnalysisField> fields,
                                                       std::span<const Vec3> points, std::span<const double> times,
                                                       const DoseOptions& dose) {
  const std::size_t nt = times.size();
  std::vector<std::vector<float>> out(fields.size(), std::vector<float>(points.size() * nt));
  std::vector<Field> plain;
  for (const AnalysisField& f : fields)
    if (!f.fed()) plain.push_back(*f.field);
  const bool with_fed = plain.size() < fields.size();
  const double time_scale = ScalingOf(model.experiment().info).time;
  // A standing dose has its sub-steps too: a block holds as many points as its pairs allow.
  const std::size_t per_point =
      with_fed ? std::max(nt, static_cast<std::size_t>(times.back() - times.front()) + nt) : nt;
  const std::size_t block = std::max<std::size_t>(1, kPairsPerBlock / std::max<std::size_t>(1, per_point));
  for (std::size_t p0 = 0; p0 < points.size(); p0 += block) {
    if (p0 > 0 && !Checkpoint()) return Cancelled();
    const std::span<const Vec3> these = points.subspan(p0, std::min(block, points.size() - p0));
    PointValues values;
    if (!plain.empty()) {
      std::vector<double> at_times;
      std::vector<Vec3> at_points;
      for (const Vec3& p : these) {
        at_times.insert(at_times.end(), times.begin(), times.end());
        at_points.insert(at_points.end(), nt, p);
      }
      auto at = model.AtEach(at_times, plain, at_points);
      if (!at.ok()) return at.status();
      values = std::move(*at);
    }
    std::vector<std::vector<double>> fed;
    if (with_fed) fed = StandingFed(model, these, times, dose, time_scale);
    for (std::size_t f = 0, next_plain = 0; f < fields.size(); ++f) {
      float* to = out[f].data() + p0 * nt;
      if (fields[f].fed()) {
        for (std::size_t p = 0; p < these.size(); ++p)
          for (std::size_t t = 0; t < nt; ++t) to[p * nt + t] = static_cast<float>(fed[p][t]);
      } else {
        const std::vector<double>& from = values[next_plain++];
        for (std::size_t i = 0; i < from.size(); ++i) to[i] = static_cast<float>(from[i]);
      }
    }
  }
  return out;
}

ExperimentMapping MappingBetween(const Experiment& a, const Experiment& b, bool froude, double shift_s) {
  ExperimentMapping m;
  m.ignition_a_s = IgnitionTime(a);
  m.ignition_b_s = IgnitionTime(b);
  m.shift_s = shift_s;
  const Tunnel& ta = a.info.tunnel;
  const Tunnel& tb = b.info.tunnel;
  if (froude) {
    const double n = ScalingOf(a.info).length / ScalingOf(b.info).length;  // B metres per A metre
    m.length_scale = {n, n, n};
    m.time_scale = std::sqrt(n);
  } else {
    m.length_scale = {tb.length_m / ta.length_m, tb.width_m / ta.width_m, tb.height_m / ta.height_m};
  }
  return m;
}

}  // namespace ts::core
