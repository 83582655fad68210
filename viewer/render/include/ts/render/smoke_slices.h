// Smoke slices across the tunnel (seed section 5.3.2, Algorithm 1): one slice per grid x index, a
// triangle mesh over that slice's y-z grid points. Each vertex holds the temperatures of the two
// keyframes around the playback time as two attributes; the vertex shader interpolates them by a
// uniform every frame, so a new keyframe pair is uploaded only when playback crosses a keyframe.
// Slices are drawn back to front from the camera with alpha blending and depth writes off.
//
// Unknown values (NaN) are uploaded as the ambient temperature: where the server knows nothing,
// nothing is drawn.
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "ts/render/frame_context.h"
#include "ts/render/renderer.h"
#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::render {

// Indices of slices at `slice_x` ordered farthest first from a camera at x = `eye_x` (slices are
// planes of constant x, so distance along x orders them).
std::vector<int> BackToFront(std::span<const float> slice_x, float eye_x);

// The triangle list of one ny x nz slice whose vertex (j, k) is j*nz + k: two triangles per cell.
std::vector<std::uint32_t> SliceTriangles(int ny, int nz);

class SmokeSlices {
 public:
  static Result<std::unique_ptr<SmokeSlices>> Create(Renderer& renderer, const TunnelScene& scene);

  // Binds keyframes `before` and `after` (the two around the playback time). kInvalidArgument when
  // their shapes differ, a slice has fewer than 2 x 2 points, or values_c does not match the grid.
  Status SetKeyframes(Renderer& renderer, const TemperatureGrid& before, const TemperatureGrid& after);
  void Clear();
  bool empty() const { return slices_.empty(); }
  int slice_count() const { return static_cast<int>(slices_.size()); }

  // Draws every slice back to front. `mix` in [0, 1]: 0 is `before`, 1 is `after`.
  Status Draw(Renderer& renderer, const FrameContext& frame, float mix);

  // The highest temperature at `mix` over slices with x in [x_lo, x_hi] (the nearest slice when
  // none lies inside); the ambient temperature when empty.
  float MaxTemperature(float x_lo, float x_hi, float mix) const;

 private:
  SmokeSlices() = default;
  TunnelScene scene_;
  std::unique_ptr<ShaderProgram> program_;
  TemperatureGrid shape_;  // the bound grid's shape (values unused)
  std::vector<std::unique_ptr<Mesh>> slices_;
  std::vector<float> slice_x_;
  std::vector<float> before_, after_;  // as uploaded (NaN replaced)
};

}  // namespace ts::render
