// Draws a ParticleSystem's particles as billboards facing the camera and stretched along each
// particle's flight (so they lean with the flow), with a procedural, emissive fire texture added to
// the picture (Blend::kGlow), fading with ParticleAlpha and near the tunnel's surfaces (seed section
// 5.3.6).
//
// Transparency: Prepare sorts the particles back to front by their distance along x from the eye
// (then by full distance), the order the smoke slices use, so that DrawFartherThan(d) draws the run
// of particles farther along x than d: called before each slice (SmokeSlices::Draw's hook), it
// interleaves particles and slices correctly from any viewpoint.
//
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <vector>

#include "ts/render/flame_particles.h"
#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

// A particle's size (m): 0.22 of the tunnel's height (a quad 0.7 of it across and 1.5 of it along
// its flight), within 0.02 .. 1.8 m, so that a model tunnel's flames are to its scale. (0.3 and
// 2.4 m cost 3 ms a frame more on llvmpipe at 1280x720: the particles' fill.)
float ParticleSizeM(const TunnelScene& scene);

// Indices of `particles` farthest first: by |x - eye_x|, then by distance to `eye`.
std::vector<int> ParticlesBackToFront(std::span<const Particle> particles, const glm::vec3& eye);

class ParticleDraw {
 public:
  static Result<std::unique_ptr<ParticleDraw>> Create(Renderer& renderer, const TunnelScene& scene);

  // Uploads `particles` sorted for `frame`'s eye; the next DrawFartherThan calls walk that order.
  Status Prepare(Renderer& renderer, std::span<const Particle> particles, const FrameContext& frame);
  // Draws the not yet drawn particles farther along x from the eye than `distance_x`; all the rest
  // for a negative `distance_x`.
  Status DrawFartherThan(Renderer& renderer, const FrameContext& frame, float distance_x);

 private:
  ParticleDraw() = default;
  TunnelScene scene_;
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<Mesh> mesh_;
  std::size_t capacity_ = 0;
  std::vector<float> distance_x_;  // per uploaded particle, in draw order
  std::size_t next_ = 0;
};

}  // namespace ts::render
