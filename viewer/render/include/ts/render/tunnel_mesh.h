// The tunnel box as opaque geometry: road, two walls and ceiling facing inwards (the portals stay
// open), drawn with the procedural "tunnel" program and lit by evenly spaced ceiling lamps and the
// fire's glow. With FrameContext::quality kFast each surface (road, walls, ceiling) is drawn with
// its own program, the tunnel shader compiled with TS_SURFACE: the same pixels, a third of the
// material work per fragment on a CPU rasterizer.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

class TunnelMesh {
 public:
  static Result<std::unique_ptr<TunnelMesh>> Create(Renderer& renderer, const TunnelScene& scene);
  // The colour beyond the portals (daylight), also used to clear.
  static glm::vec3 BackgroundColour();

  Status Draw(Renderer& renderer, const FrameContext& frame);

 private:
  TunnelMesh() = default;
  TunnelScene scene_;
  std::vector<glm::vec3> lamps_;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<ShaderProgram> surface_programs_[3];  // road, walls, ceiling
  std::unique_ptr<Mesh> mesh_;
};

}  // namespace ts::render
