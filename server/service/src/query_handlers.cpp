#include "ts/service/query_handlers.h"

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <utility>

#include "ts/checkpoint.h"

namespace ts::service {
namespace {

template <typename T>
Result<T> Answer(Result<T> result, std::string_view fallback) {
  if (!result.ok()) return FromCoreError(result.status(), fallback);
  return std::move(result).value();
}

}  // namespace

Status FromCoreError(const Status& status, std::string_view fallback) {
  if (!status.field().empty()) return status;  // the core's checks name their field (query_checks.h)
  // The prefixes of the core's errors that name no field (field_model.cpp, interpolation_input.cpp,
  // visibility_ray.cpp) and the wire's field names they stand for.
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 3> kPrefixes{{
      {"t:", "time_s"},
      {"no live sensors", "time_s"},
      {"step_m:", "fixed_step_m"},
  }};
  const std::string& message = status.message();
  for (const auto& [prefix, field] : kPrefixes) {
    if (message.starts_with(prefix)) return status.WithField(std::string(field));
  }
  return status.WithField(std::string(fallback));
}

Result<ProbeAnswer> RunProbe(const core::FieldModel& model, const ProbeSpec& spec) {
  // In blocks, with a checkpoint between them: 10,000 points are several pieces of work, each point's
  // values the same as in one call.
  constexpr std::size_t kBlock = 1'000;
  core::PointValues values(spec.fields.size());
  const std::span<const core::Vec3> points(spec.points);
  for (std::size_t begin = 0; begin == 0 || begin < points.size(); begin += kBlock) {
    if (begin > 0 && !Checkpoint()) return Cancelled();
    auto block = model.At(spec.time_s, spec.fields, points.subspan(begin, std::min(kBlock, points.size() - begin)));
    if (!block.ok()) return FromCoreError(block.status(), "");
    for (std::size_t f = 0; f < values.size(); ++f) values[f].insert(values[f].end(), (*block)[f].begin(), (*block)[f].end());
  }
  ProbeAnswer answer{std::move(values), {}};
  for (core::Field f : spec.fields) answer.sources.push_back(model.SourceAt(spec.time_s, f));
  return answer;
}

Result<core::VisibilityAnswer> RunVisibility(const core::FieldModel& model, const VisibilitySpec& spec) {
  return Answer(core::QueryVisibility(model, spec.time_s, spec.from, spec.direction, spec.options), "");
}

Result<core::DoseAnswer> RunDose(const core::FieldModel& model, const DoseSpec& spec) {
  return Answer(core::QueryRouteDose(model, spec.query), "");
}

Result<core::SweepAnswer> RunSweep(const core::FieldModel& model, const SweepSpec& spec) {
  return Answer(core::QuerySweep(model, spec.walk.query, spec.from_s, spec.to_s, spec.every_s, spec.max_total_steps), "");
}

Result<const core::Sensor*> FindSensor(const core::Experiment& experiment, std::string_view id) {
  auto it = std::find_if(experiment.sensors.begin(), experiment.sensors.end(),
                         [&](const core::Sensor& s) { return s.id == id; });
  if (it == experiment.sensors.end()) {
    return Status::NotFound("experiment '" + experiment.info.name + "' has no sensor '" + std::string(id) + "'",
                            "sensor_id");
  }
  return &*it;
}

}  // namespace ts::service
