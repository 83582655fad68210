// How much light a smoke slice takes away (Beer–Lambert), and the moving slice in front of the
// camera (seed section 5.3.5). Pure functions, thread-safe.
//
// A slice stands for the smoke of the slab of thickness Δ (the slice spacing) around it, so its
// opacity is 1 − exp(−K·Δ) with K the extinction coefficient (natural base, 1/m). Looking through n
// slices then passes exp(−Σ K·Δ) of the light: the integral the server's visibility uses, so that
// what the picture shows matches the computed sight distance.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"

namespace ts::render {

inline constexpr float kLn10 = 2.302585093f;

// K = D·ln 10 for an optical density D per metre (base 10).
inline float ExtinctionFromOpticalDensity(float od_per_m) { return od_per_m * kLn10; }

// 1 − exp(−K·Δ), in [0, 1]; 0 for K ≤ 0 or NaN.
float SliceOpacity(float extinction_per_m, float spacing_m);

// Per grid point, the extinction coefficient (1/m) the smoke slices draw: the keyframe's
// "extinction" field, else its "optical_density" times ln 10, else (a keyframe with temperature
// only) a stand-in from the temperature rise, opacity `scene.smoke_opacity_scale` per unit of
// (T − ambient) / display span over a slab of `spacing_m`. Unknown or negative values give 0.
std::vector<float> PointExtinction(const TemperatureGrid& grid, const TunnelScene& scene, float spacing_m);

// The moving slice: the slice the camera last passed, drawn just in front of it (at x
// `x_m`) with its optical depth scaled by `weight` = the part of its slab still ahead, 1 as the
// camera reaches it falling to 0 at the next slice. Slices are at increasing x, evenly spaced.
struct MovingSlice {
  int slice = 0;
  float x_m = 0;
  float weight = 0;
};
// None when the eye is outside the slices or `slice_x` has fewer than two. `forward_x` is the
// camera's heading along x (its sign picks which neighbour is "passed"); `ahead_m` how far in
// front of the eye the moved slice sits (past the near plane).
std::optional<MovingSlice> MovingSliceFor(std::span<const float> slice_x, float eye_x, float forward_x,
                                          float ahead_m);

}  // namespace ts::render
