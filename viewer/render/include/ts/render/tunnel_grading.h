// Where the tunnel mesh's cross-section rings stand along the tunnel when its light is computed
// per vertex (TunnelMesh on the fast path): every `finest_m` near the camera, and further away in
// steps that grow with the distance, so that the interpolated light's error stays about the same
// on screen while the mesh keeps a few hundred rings for a tunnel of any length.
//
// Pure functions; thread-safe.
#pragma once

#include <vector>

namespace ts::render {

struct RingGrading {
  float finest_m = 1.0f;  // the step within finest_m / growth of the camera
  float growth = 0.1f;    // elsewhere a step is at most growth times its distance from the camera
};

// The grading TunnelMesh uses for a tunnel of this width and height: the finest step an eighth of
// the smaller of the two (1 m in a full-scale tunnel, 4 cm in a 0.3-m model), the lamp light's
// scale being the tunnel's height.
RingGrading TunnelRingGrading(float width_m, float height_m);

// The rings' x, ascending, from 0 to length_m (both included). Each step is finest_m times a
// power of two and ends on a multiple of itself, so a ring stays where it is while the camera
// moves and rings change only where the step changes (the light does not swim). A camera outside
// [0, length_m] grades from the nearer portal. Empty when length_m <= 0 or the grading is not
// positive.
std::vector<float> GradedRings(float length_m, float camera_x_m, const RingGrading& grading);

}  // namespace ts::render
