// Smoke slices across the tunnel (seed section 5.3.2, Algorithm 1): one slice per grid x index, a
// triangle mesh over that slice's y-z grid points. Each vertex holds the temperature and the
// extinction coefficient K (smoke_optics.h: from the keyframe's extinction or optical density, or a
// stand-in from temperature) of the two keyframes around the playback time; the vertex shader
// interpolates them by a uniform every frame, so a new keyframe pair is uploaded only when playback
// crosses a keyframe. Each slice's opacity is 1 - exp(-K * spacing / |cos|) (Beer–Lambert along the
// ray, |cos| its angle to the tunnel's axis, at least 0.3), its grey by the optical density (dense
// smoke black, thin grey), lit by the lamps and, near it, by the fire (smoke.vert, smoke.frag). No
// smoke is drawn above the fire threshold; there each slice also draws its flames, an animated
// emissive texture in a pass of its own added to the picture (Blend::kGlow, flame.frag) right after
// its smoke, so that nearer slices dim them. The slice the camera last passed moves along in front
// of it with its remaining share of optical depth (section 5.3.5).
//
// Transparency: slices are drawn back to front with alpha blending and depth writes off. Slices
// are planes of constant x, so the distance along x orders them exactly from any viewpoint inside
// the tunnel; other transparent things (flame particles) are merged into that order through the
// `before_slice` hook of Draw. Sorting was chosen over weighted order-independent transparency
// because Beer–Lambert over the slices is an "over" product that weighted OIT only approximates,
// and the order is known for free.
//
// Fast path (FrameContext::quality kFast), the same pixels for less work: a slice whose every
// fragment the shader would discard (clear air in both keyframes, nowhere near burning) is not
// drawn, and a slice nowhere near the flame threshold in either keyframe is drawn with the smoke
// program compiled without its flame part (TS_NO_FLAME), and without its fire-box soft edge too
// (TS_NO_BOX) when more than a slab from the box along x.
//
// Unknown values (NaN) are uploaded as the ambient temperature: where the server knows nothing,
// nothing is drawn.
// Ownership: created from and drawn with one Renderer, which must outlive it. Not thread-safe.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <utility>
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

// The flames start this far (degC) below the fire threshold, so that the burning region's outline
// is the flame texture's and not the grid's (flame.frag, smoke.frag use the same).
inline constexpr float kFlameOnsetC = 60.0f;

// The temperature (degC) as the flames and Algorithm 1 count it at `p` (burning.glsl, the same
// formula): over the burning fuel (the fire box's footprint, faded over a quarter of its width
// around it) the rise above ambient counts 2.5 times, so that the gas there burns from 40 % of the
// threshold's rise; elsewhere `t_c` itself.
float BurningTemperatureC(const TunnelScene& scene, const glm::vec3& p, float t_c);

// How far the fire's light reaches into the smoke (m; it falls to half there): half the fire box's
// length or 0.6 of the tunnel's height, the larger, so that only the smoke near the fire is tinted.
float FireReachM(const TunnelScene& scene);
// The size of the flames' texture (m): half the fire box's width or the tunnel's height, the smaller.
float FlameScaleM(const TunnelScene& scene);

// The triangle list of one ny x nz slice whose vertex (j, k) is j*nz + k: two triangles per cell.
std::vector<std::uint32_t> SliceTriangles(int ny, int nz);

// One slice draw: slice `slice` placed at x `x_m` with its optical depth times `depth_scale`.
struct SliceDraw {
  int slice = 0;
  float x_m = 0;
  float depth_scale = 1;
};

class SmokeSlices {
 public:
  static Result<std::unique_ptr<SmokeSlices>> Create(Renderer& renderer, const TunnelScene& scene);

  // Binds keyframes `before` and `after` (the two around the playback time). kInvalidArgument when
  // their shapes differ, a slice has fewer than 2 x 2 points, or values_c does not match the grid.
  Status SetKeyframes(Renderer& renderer, const TemperatureGrid& before, const TemperatureGrid& after);
  void Clear();
  bool empty() const { return slices_.empty(); }
  int slice_count() const { return static_cast<int>(slices_.size()); }

  // The slices in the order Draw draws them (farthest along x first, the moving slice last).
  std::vector<SliceDraw> DrawOrder(const FrameContext& frame) const;
  // The lowest and highest x of the slices the fast path draws this frame (the clear ones left
  // out, the moving slice where it moved to); nothing when it draws none.
  std::optional<std::pair<float, float>> FastDrawnRangeX(const FrameContext& frame) const;

  // Draws every slice back to front. `mix` in [0, 1]: 0 is `before`, 1 is `after`. When given,
  // `before_slice(d)` runs before each slice, d being that slice's distance along x from the eye,
  // and once more at the end with d = -1, so that a caller can draw what lies farther than d.
  Status Draw(Renderer& renderer, const FrameContext& frame, float mix,
              const std::function<Status(float distance_x)>& before_slice = {});

  // The slice spacing along x (m) of the bound grid; the tunnel's length for a single slice.
  float spacing_m() const { return spacing_m_; }
  // The bound grid's shape (its values are not kept there), and the per-point temperature (degC)
  // and extinction (1/m) at `mix` as uploaded; empty when no keyframes are bound.
  const TemperatureGrid& shape() const { return shape_; }
  std::vector<float> Temperature(float mix) const { return Mixed(before_, after_, mix); }
  std::vector<float> Extinction(float mix) const { return Mixed(ext_before_, ext_after_, mix); }
  // The x of each slice, increasing.
  const std::vector<float>& slice_x() const { return slice_x_; }

  // The highest temperature at `mix` over slices with x in [x_lo, x_hi] (the nearest slice when
  // none lies inside); the ambient temperature when empty.
  float MaxTemperature(float x_lo, float x_hi, float mix) const;

  // What the fast path does with a slice, from its bound keyframes.
  enum class SliceKind : std::uint8_t { kClear, kSmokeOnly, kSmokeAndFlame };
  SliceKind kind(int slice) const { return kinds_[static_cast<std::size_t>(slice)]; }

 private:
  SmokeSlices() = default;
  static std::vector<float> Mixed(const std::vector<float>& a, const std::vector<float>& b, float mix);
  TunnelScene scene_;
  void Classify();
  Status BuildFlameMeshes(Renderer& renderer);
  std::unique_ptr<ShaderProgram> program_;
  std::unique_ptr<ShaderProgram> smoke_only_;  // TS_NO_FLAME
  std::unique_ptr<ShaderProgram> smoke_far_;   // TS_NO_FLAME and TS_NO_BOX: slices far from the fire box
  std::unique_ptr<ShaderProgram> flame_;       // flame.frag, the emissive pass
  std::vector<glm::vec3> lamps_;
  // Per slice, its burning triangles for the flame pass (null: none, or not kSmokeAndFlame).
  std::vector<std::unique_ptr<Mesh>> flame_meshes_;
  std::vector<SliceKind> kinds_;
  TemperatureGrid shape_;  // the bound grid's shape (values unused)
  std::vector<std::unique_ptr<Mesh>> slices_;
  std::vector<float> slice_x_;
  std::vector<float> before_, after_;  // as uploaded (NaN replaced)
  std::vector<float> ext_before_, ext_after_;  // K, 1/m, as uploaded
  float spacing_m_ = 1.0f;
};

}  // namespace ts::render
