// Checking a scene's spec (tunnelsight.v1.SceneSpec) against its experiment's tunnel: what the
// server will compute for it, or an error naming the offending field as the client wrote it
// ("spec.fields", "spec.nx", "spec.plane.position_m", ...). Rules (proto/README.md, "Scenes"):
//   - fields: at least one, distinct, each a core field name (temperature, optical_density,
//     extinction, visibility, o2, co, co2);
//   - method: "" (the default, trend), "trend", "pile", "idw", "rbf", or any other name the core accepts;
//   - encoding: FLOAT32, QUANT16 or QUANT8;
//   - region: none (the whole tunnel [0, L] x [-W/2, W/2] x [0, H]); a box (finite corners, lo <= hi,
//     inside the tunnel with 1 um of slack); or a plane normal to x, y or z at a position within the
//     tunnel's extent along that axis, spanning the tunnel along the other two: the grid has one
//     point along its axis, whatever n the spec gives there;
//   - nx, ny, nz >= 1 on the axes that are not the plane's; nx*ny*nz <= max_points
//     (RESOURCE_EXHAUSTED, naming the largest of them); one keyframe's values must fit in one
//     message (RESOURCE_EXHAUSTED, "spec.fields").
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/field_model.h"
#include "ts/core/grid.h"
#include "ts/core/interpolation.h"
#include "ts/proto/framing.h"
#include "ts/proto/vocabulary_wire.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::stream {

namespace v1 = ::tunnelsight::v1;

using Encoding = proto::Encoding;
using proto::ToProto;  // Encoding (ts/proto/vocabulary_wire.h)

// Bytes per grid point on the wire: 4, 2 or 1.
std::size_t BytesPerValue(Encoding encoding);

struct SceneLimits {
  std::size_t max_points = 4'000'000;
  std::size_t max_message_bytes = proto::kMaxMessageBytes;
};

// What a scene computes, checked.
struct ScenePlan {
  std::string experiment;
  std::vector<core::Field> fields;  // in the spec's order
  bool nearest_sensor = false;      // also "nearest_sensor_m"
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
  core::GridSpec grid;
  Encoding encoding = Encoding::kFloat32;

  // The values of one keyframe, all fields together, in bytes on the wire.
  std::size_t value_bytes() const;
};

// The plan of `spec` in `tunnel` (spec.experiment is taken as it is: the caller has found it).
Result<ScenePlan> CheckSceneSpec(const v1::SceneSpec& spec, const core::Tunnel& tunnel, const SceneLimits& limits = {});

}  // namespace ts::stream
