#include "ts/service/frame_builder.h"

#include <algorithm>

namespace ts::service {
namespace {

Status FieldsError(std::string message) { return Status::InvalidArgument(std::move(message), "fields"); }

}  // namespace

bool FeedsTemperature(const core::Sensor& sensor) {
  return sensor.quantity == core::Quantity::kTemperature &&
         (sensor.kind == core::SensorKind::kThermocouple || sensor.kind == core::SensorKind::kPlateThermometer);
}

Result<std::vector<core::Field>> CheckFields(const std::vector<std::string>& fields) {
  if (fields.empty()) return FieldsError("no field requested");
  std::vector<core::Field> out;
  for (const std::string& name : fields) {
    auto f = core::ParseField(name);
    if (!f.ok()) return FieldsError(f.status().message());
    if (std::find(out.begin(), out.end(), *f) != out.end()) return FieldsError("field '" + name + "' is requested twice");
    out.push_back(*f);
  }
  return out;
}

Result<Frame> BuildFrame(const core::FieldModel& model, const FrameSpec& spec) {
  auto values = model.OnGrid(spec.time_s, spec.fields, spec.grid);
  if (!values.ok()) return values.status();
  Frame frame{spec.time_s, spec.grid, {}};
  for (std::size_t f = 0; f < spec.fields.size(); ++f)
    frame.fields.push_back({std::string(core::FieldName(spec.fields[f])), std::move(values->fields[f].values)});
  return frame;
}

}  // namespace ts::service
