#include "ts/service/frame_builder.h"

#include <algorithm>
#include <span>

#include "ts/core/pile_interpolation.h"

namespace ts::service {
namespace {

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

template <std::size_t N>
std::string Join(const std::array<std::string_view, N>& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

RequestError FieldsError(std::string message) { return {Status::InvalidArgument(std::move(message)), "fields"}; }

}  // namespace

bool FeedsTemperature(const core::Sensor& sensor) {
  return sensor.quantity == core::Quantity::kTemperature &&
         (sensor.kind == core::SensorKind::kThermocouple || sensor.kind == core::SensorKind::kPlateThermometer);
}

Checked<std::vector<std::string>> CheckFields(const std::vector<std::string>& fields) {
  if (fields.empty()) return FieldsError("no field requested (served: " + Join(kServedFields) + ")");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (!Contains(kFieldNames, f)) {
      return FieldsError("unknown field '" + f + "' (fields: " + Join(kFieldNames) + ")");
    }
    if (!Contains(kServedFields, f)) {
      return FieldsError("field '" + f + "' is not served yet (served: " + Join(kServedFields) + ")");
    }
    if (std::find(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(i), f) !=
        fields.begin() + static_cast<std::ptrdiff_t>(i)) {
      return FieldsError("field '" + f + "' is requested twice");
    }
  }
  return fields;
}

core::ScalarField TemperatureField(const core::Experiment& experiment, double time_s, const core::GridSpec& grid) {
  std::vector<core::PointSample> samples;
  for (const core::Sensor& sensor : experiment.sensors) {
    if (!FeedsTemperature(sensor)) continue;
    for (const auto& s : core::SamplesAt(std::span(&sensor, 1), core::Quantity::kTemperature, time_s)) {
      samples.push_back(s);
    }
  }
  return core::PileInterpolator(samples).Evaluate(grid);
}

Result<Frame> BuildFrame(const core::Experiment& experiment, const FrameSpec& spec) {
  Frame frame{spec.time_s, spec.grid, {}};
  for (const std::string& name : spec.fields) {
    if (name != "temperature") return Status::Internal("the frame builder cannot compute field '" + name + "'");
    frame.fields.push_back({name, TemperatureField(experiment, spec.time_s, spec.grid).values});
  }
  return frame;
}

}  // namespace ts::service
