// The experiment's sensors marked in 3D: a small self-lit cyan box at each sensor's position, the
// picked one larger and magenta (the viewer's sensor panel picks it). Opaque, drawn with the
// opaque scene, so smoke in front of a sensor hides it like everything else.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/status.h"

namespace ts::render {

inline constexpr float kSensorBoxM = 0.25f;        // edge of a sensor's box at full scale
inline constexpr float kPickedSensorBoxM = 0.45f;  // edge of the picked one's

class SensorMarks {
 public:
  static Result<std::unique_ptr<SensorMarks>> Create(Renderer& renderer);

  // Marks `positions` (m), `picked` (an index into them, or -1) highlighted, the boxes' edges
  // times `length_scale` (tunnel_scene.h LengthScale). Nothing is drawn for no positions. One
  // mesh for all of them: one draw call whatever their number.
  Status Set(Renderer& renderer, std::span<const glm::vec3> positions, int picked, float length_scale = 1.0f);
  bool empty() const { return mesh_ == nullptr; }
  Status Draw(Renderer& renderer, const FrameContext& frame);

 private:
  SensorMarks() = default;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> mesh_;
};

}  // namespace ts::render
