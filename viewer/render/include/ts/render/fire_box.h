// The fire source box at the experiment's fire position and size, drawn as a burning pool: opaque,
// a steel pan whose fuel surface burns with the fire (FrameContext::fire_glow), its sides sooted
// and lit from above.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

class FireBox {
 public:
  static Result<std::unique_ptr<FireBox>> Create(Renderer& renderer, const TunnelScene& scene);
  Status Draw(Renderer& renderer, const FrameContext& frame);

 private:
  FireBox() = default;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> mesh_;
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // the box's corners, m
};

}  // namespace ts::render
