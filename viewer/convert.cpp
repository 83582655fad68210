#include "convert.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ts::viewer {
namespace {

glm::vec3 ToVec3(const std::array<double, 3>& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

client::SceneSpec ViewerSceneSpec(const client::ExperimentMetadata& metadata, client::Encoding encoding) {
  client::SceneSpec spec;
  spec.experiment = metadata.name;
  spec.fields = {kTemperatureField, kOpticalDensityField};
  const double length = metadata.tunnel_size_m[0];
  spec.nx = std::clamp(static_cast<int>(std::lround(length / 8.0)) + 1, 16, 128);
  spec.ny = 9;
  spec.nz = 9;
  spec.encoding = encoding;
  // The distance to the nearest live sensor, for the section's overlay of where the field is guessed.
  spec.nearest_sensor = true;
  return spec;
}

Result<ViewerKeyframe> ToViewerKeyframe(const client::Keyframe& keyframe) {
  const std::string at = "the server's keyframe at t = " + std::to_string(keyframe.time_s) + " s";
  if (keyframe.Field(kTemperatureField) == nullptr) return Status::InvalidArgument(at + " has no temperature field");
  const client::Grid& g = keyframe.grid;
  if (g.nx < 1 || g.ny < 1 || g.nz < 1) return Status::InvalidArgument(at + " has an empty grid");
  ViewerKeyframe out;
  out.index = keyframe.index;
  out.spec_version = keyframe.spec_version;
  render::TemperatureGrid& grid = out.grid;
  grid.time_s = keyframe.time_s;
  grid.origin_m = ToVec3(g.origin_m);
  grid.spacing_m = ToVec3(g.spacing_m);
  grid.nx = g.nx;
  grid.ny = g.ny;
  grid.nz = g.nz;
  auto check_size = [&](const client::KeyframeField& field) -> Status {
    if (field.values.size() == grid.size()) return Status::Ok();
    return Status::InvalidArgument(at + ": field " + field.name + " has " + std::to_string(field.values.size()) +
                                   " values for a " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" +
                                   std::to_string(g.nz) + " grid");
  };
  for (const client::KeyframeField& field : keyframe.fields) {
    TS_RETURN_IF_ERROR(check_size(field));
    if (field.name == kTemperatureField) {
      grid.values_c = field.values;
    } else {
      grid.fields[field.name] = field.values;
    }
  }
  return out;
}

std::vector<glm::vec3> SensorPositions(const std::vector<client::SensorInfo>& sensors) {
  std::vector<glm::vec3> out;
  out.reserve(sensors.size());
  for (const auto& s : sensors) out.push_back(ToVec3(s.position_m));
  return out;
}

render::TunnelScene ToTunnelScene(const client::ExperimentMetadata& metadata, float ambient_c) {
  render::TunnelScene scene;
  scene.tunnel_size_m = ToVec3(metadata.tunnel_size_m);
  scene.fire_base_centre_m = ToVec3(metadata.fire_base_centre_m);
  scene.fire_size_m = ToVec3(metadata.fire_size_m);
  scene.hrr_times_s = metadata.hrr_times_s;
  scene.hrr_kw = metadata.hrr_kw;
  scene.ambient_c = ambient_c;
  scene.fire_temperature_c = static_cast<float>(metadata.fire_temperature_c);
  scene.ventilation_m_s = static_cast<float>(std::abs(metadata.ventilation_velocity_m_s.value_or(0.0)));
  if (auto range = metadata.ranges.find("temperature_c"); range != metadata.ranges.end() &&
                                                          range->second.second > range->second.first) {
    scene.display_min_c = static_cast<float>(range->second.first);
    scene.display_max_c = static_cast<float>(range->second.second);
  } else {
    // No display range: span from ambient to well above the flame threshold.
    scene.display_min_c = ambient_c;
    scene.display_max_c = std::max(scene.fire_temperature_c * 2.5f, ambient_c + 100.0f);
  }
  return scene;
}

}  // namespace ts::viewer
