// Visibility along a sight line (physics.md 2.3-2.4, the seed's Algorithm 3 done properly): from a
// point in a direction, the distance at which the extinction integrated along the ray reaches the
// visibility factor C, or where the ray leaves the tunnel (wall, ceiling, road, portal), or the cap.
//
// Two integrators over the same trilinear field (field_sampling.h):
//  - exact: walks the grid cells the ray crosses (a 3-D DDA: the next plane per axis, no division
//    or floor per cell), reading each cell's eight corners once; inside each cell the trilinear
//    field is a cubic in the distance, integrated exactly (two-point Gauss), and only the cell where
//    the threshold falls is solved for the crossing, by safeguarded Newton iteration;
//  - fixed-step: trapezoids of length `step_m` with a linear crossing, to compare against.
// Pure and thread-safe. Never returns NaN or infinity; bad queries are kInvalidArgument, a fixed
// step too short for the ray kResourceExhausted.
#pragma once

#include <cstddef>
#include <string_view>

#include "ts/core/experiment.h"
#include "ts/core/grid.h"
#include "ts/status.h"

namespace ts::core {

enum class RayEnd { kThreshold, kWall, kCeiling, kRoad, kPortal, kCap };
std::string_view RayEndName(RayEnd end);  // "threshold", "wall", "ceiling", "road", "portal", "cap"

struct RayQuery {
  Vec3 origin;               // inside the tunnel box
  Vec3 direction;            // any length > 0
  double visibility_factor = kDefaultVisibilityFactor;  // C: the optical depth (natural base) at which sight ends
  double max_distance_m = kDefaultMaxVisibilityM;       // the cap
};

struct RayResult {
  double distance_m = 0;
  RayEnd reason = RayEnd::kCap;
  Vec3 end;
  double optical_depth = 0;  // the integral of K reached at `end` (natural base)
};

// `extinction` is K in 1/m (natural base) on a grid in the tunnel's coordinates.
Result<RayResult> TraceVisibilityExact(const ScalarField& extinction, const Tunnel& tunnel, const RayQuery& query);
// The most steps the fixed-step integrator takes: a step shorter than the ray's length over this is
// kResourceExhausted ("step_m: ..."), so that no step is too short to advance the ray.
inline constexpr std::size_t kMaxFixedSteps = 1'000'000;
Result<RayResult> TraceVisibilityFixedStep(const ScalarField& extinction, const Tunnel& tunnel, const RayQuery& query,
                                           double step_m);

}  // namespace ts::core
