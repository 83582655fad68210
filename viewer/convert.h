// The edge between the client library's structs and the renderer's: frames become temperature
// grids, metadata becomes the scene description. Pure functions, thread-safe.
#pragma once

#include <optional>

#include "ts/client/client.h"
#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

// The request for the keyframe at `time_s`: temperature over the whole tunnel, about one slice
// every 8 m along x (16 to 128 slices) and 9 x 9 points across.
client::FrameRequest KeyframeRequest(const client::ExperimentMetadata& metadata, double time_s);

// kInvalidArgument when the frame has no "temperature" field, a degenerate grid, or a field whose
// size does not match the grid.
Result<render::TemperatureGrid> ToTemperatureGrid(const client::Frame& frame);

// The scene of an experiment; `ambient_c` is the air before the fire (the metadata's
// ambient_temperature_c).
render::TunnelScene ToTunnelScene(const client::ExperimentMetadata& metadata, float ambient_c);

}  // namespace ts::viewer
