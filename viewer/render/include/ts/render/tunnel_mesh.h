// The tunnel box as opaque geometry: road, two walls and ceiling facing inwards (the portals stay
// open), drawn with the procedural "tunnel" program and lit by evenly spaced ceiling lamps and the
// fire's glow (tunnel_light.glsl). With FrameContext::quality kFast each surface (road, walls,
// ceiling) is drawn with its own program, the tunnel shader compiled with TS_SURFACE: the same
// pixels, a third of the material work per fragment on a CPU rasterizer. With
// FrameContext::vertex_light too, the light is computed at the vertices of a mesh graded finer
// near the camera (tunnel_grading.h, rebuilt when the camera's move changes its rings) and
// interpolated: the one approximation here, measured in docs/bench/viewer-frame-rate.md.
// A model tunnel (LengthScale s < 1) is built and shaded as its full-scale twin (every length / s:
// road markings, tiles, lamp spacing, light falloff and haze as in a road tunnel) and drawn with
// the view scaled by s, so that its pixels and depths land where the model's own metres put them.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/tunnel_grading.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

class TunnelMesh {
 public:
  static Result<std::unique_ptr<TunnelMesh>> Create(Renderer& renderer, const TunnelScene& scene);
  // The colour beyond the portals (daylight), also used to clear.
  static glm::vec3 BackgroundColour();

  Status Draw(Renderer& renderer, const FrameContext& frame);

  // The triangles of one surface in a mesh.
  struct TriangleRange {
    std::size_t first = 0, count = 0;
  };

 private:
  TunnelMesh() = default;
  Status UpdateGradedMesh(Renderer& renderer, float camera_x_m);

  TunnelScene scene_;  // the full-scale twin: lengths / unit_
  float unit_ = 1;     // LengthScale of the scene as given
  RingGrading grading_;
  std::vector<glm::vec3> lamps_;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<ShaderProgram> surface_programs_[3];     // road, walls, ceiling
  std::unique_ptr<ShaderProgram> vertex_lit_programs_[3];  // the same with TS_VERTEX_LIGHT
  std::unique_ptr<Mesh> whole_mesh_;  // one quad per surface piece
  TriangleRange whole_ranges_[3];
  std::unique_ptr<Mesh> graded_mesh_;
  std::vector<float> rings_;
  TriangleRange graded_ranges_[3];
};

}  // namespace ts::render
