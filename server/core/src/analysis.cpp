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

// FED at `times` for a person standing at `point` from times.front().
std::vector<double> StandingFed(const FieldModel& model, const Vec3& point, std::span<const double> times,
                                const DoseOptions& dose, double time_scale) {
  std::vector<TimedPoint> walk;
  std::vector<std::size_t> asked;  // walk index of each asked time
  for (std::size_t t = 0; t < times.size(); ++t) {
    if (t > 0) {
      const double gap = times[t] - times[t - 1];
      const int pieces = static_cast<int>(std::ceil(gap / kMaxDoseStepS));
      for (int k = 1; k < pieces; ++k) walk.push_back({times[t - 1] + gap * k / pieces, point});
    }
    asked.push_back(walk.size());
    walk.push_back({times[t], point});
  }
  const std::vector<Conditions> conditions = model.ConditionsAlong(walk);
  const RouteDose integrated = IntegrateDose(walk, conditions, dose, DoseRule::kTrapezoid, time_scale);
  std::vector<double> out;
  out.reserve(times.size());
  for (std::size_t i : asked) out.push_back(integrated.steps[i].dose.fed());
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
  std::vector<std::vector<float>> out(fields.size(), std::vector<float>(points.size() * times.size()));
  std::vector<Field> plain;
  for (const AnalysisField& f : fields)
    if (!f.fed()) plain.push_back(*f.field);
  const double time_scale = ScalingOf(model.experiment().info).time;
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (p > 0 && !Checkpoint()) return Cancelled();
    std::vector<double> fed;
    if (std::any_of(fields.begin(), fields.end(), [](const AnalysisField& f) { return f.fed(); }))
      fed = StandingFed(model, points[p], times, dose, time_scale);
    PointValues values;
    if (!plain.empty()) {
      const std::vector<Vec3> here(times.size(), points[p]);
      auto at = model.AtEach(times, plain, here);
      if (!at.ok()) return at.status();
      values = std::move(*at);
    }
    for (std::size_t f = 0, next_plain = 0; f < fields.size(); ++f) {
      const std::vector<double>& from = fields[f].fed() ? fed : values[next_plain++];
      std::transform(from.begin(), from.end(), out[f].begin() + static_cast<std::ptrdiff_t>(p * times.size()),
                     [](double v) { return static_cast<float>(v); });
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
