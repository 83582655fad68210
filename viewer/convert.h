// The edge between the client library's structs and the renderer's: the scene the viewer asks the
// server for, its keyframes become temperature grids (plus the optical density the HUD and later
// effects use), metadata becomes the scene description. Pure functions, thread-safe.
#pragma once

#include <cstdint>
#include <vector>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

// The fields the viewer renders, in the order it asks for them.
inline constexpr const char* kTemperatureField = "temperature";
inline constexpr const char* kOpticalDensityField = "optical_density";

// The scene the viewer opens: temperature and optical density over the whole tunnel, about one
// slice every 8 m along x (16 to 128 slices) and 9 x 9 points across, in `encoding`.
client::SceneSpec ViewerSceneSpec(const client::ExperimentMetadata& metadata, client::Encoding encoding);

// One keyframe as the viewer holds it: the temperature in grid.values_c, every other field the
// server sent (optical_density, ...) in grid.fields under its wire name.
struct ViewerKeyframe {
  std::uint32_t index = 0;  // into the scene's keyframe times
  std::uint64_t spec_version = 0;  // of the scene spec it was made for
  std::uint64_t connection = 0;    // which of the viewer's connections brought it (SceneStream)
  render::TemperatureGrid grid;
};

// kInvalidArgument, naming the keyframe's time and the field, when the keyframe has no
// "temperature" field, a degenerate grid, or a field whose size does not match the grid.
Result<ViewerKeyframe> ToViewerKeyframe(const client::Keyframe& keyframe);

// The scene of an experiment; `ambient_c` is the air before the fire (the metadata's
// ambient_temperature_c).
render::TunnelScene ToTunnelScene(const client::ExperimentMetadata& metadata, float ambient_c);

// The sensors' positions (m), in the metadata's order: what the scene marks.
std::vector<glm::vec3> SensorPositions(const std::vector<client::SensorInfo>& sensors);

}  // namespace ts::viewer
