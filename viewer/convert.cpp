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

client::FrameRequest KeyframeRequest(const client::ExperimentMetadata& metadata, double time_s) {
  client::FrameRequest request;
  request.experiment = metadata.name;
  request.time_s = time_s;
  request.fields = {"temperature"};
  const double length = metadata.tunnel_size_m[0];
  request.nx = std::clamp(static_cast<int>(std::lround(length / 8.0)) + 1, 16, 128);
  request.ny = 9;
  request.nz = 9;
  return request;
}

Result<render::TemperatureGrid> ToTemperatureGrid(const client::Frame& frame) {
  auto field = frame.fields.find("temperature");
  if (field == frame.fields.end()) {
    return Status::InvalidArgument("the server's frame at t = " + std::to_string(frame.time_s) +
                                   " s has no temperature field");
  }
  if (frame.nx < 1 || frame.ny < 1 || frame.nz < 1) {
    return Status::InvalidArgument("the server's frame has an empty grid");
  }
  render::TemperatureGrid grid;
  grid.time_s = frame.time_s;
  grid.origin_m = ToVec3(frame.origin_m);
  grid.spacing_m = ToVec3(frame.spacing_m);
  grid.nx = frame.nx;
  grid.ny = frame.ny;
  grid.nz = frame.nz;
  if (field->second.size() != grid.size()) {
    return Status::InvalidArgument("the server's temperature field has " + std::to_string(field->second.size()) +
                                   " values for a " + std::to_string(frame.nx) + "x" + std::to_string(frame.ny) +
                                   "x" + std::to_string(frame.nz) + " grid");
  }
  grid.values_c = field->second;
  return grid;
}

render::TunnelScene ToTunnelScene(const client::ExperimentMetadata& metadata, float ambient_c) {
  render::TunnelScene scene;
  scene.tunnel_size_m = ToVec3(metadata.tunnel_size_m);
  scene.fire_base_centre_m = ToVec3(metadata.fire_base_centre_m);
  scene.fire_size_m = ToVec3(metadata.fire_size_m);
  scene.ambient_c = ambient_c;
  scene.fire_temperature_c = static_cast<float>(metadata.fire_temperature_c);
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
