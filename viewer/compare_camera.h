// The split view's one camera (issue 18): B's camera is A's mapped into B's tunnel. By default a
// point keeps its fraction of each tunnel (x / L, y / W, z / H: the same place relative to portal,
// centreline and road); with --froude by the scale ratio (x N_A / N_B on every axis, a model's
// tunnel being the full one shrunk). The view direction and field of view stay A's, so both
// halves look the same way (a fraction mapping would tilt a slanted view where the tunnels'
// proportions differ). Pure, thread-safe.
#pragma once

#include <array>
#include <glm/glm.hpp>

#include "compare_options.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"

namespace ts::viewer {

struct CompareSpace {
  std::array<double, 3> size_a{1, 1, 1}, size_b{1, 1, 1};  // length, width, height (m)
  bool froude = false;
  double length_scale = 1;  // with froude: N_A / N_B, B metres per A metre

  glm::dvec3 ToB(const glm::dvec3& a) const;
  glm::dvec3 ToA(const glm::dvec3& b) const;
  // A coordinate on one axis (0 x, 1 y, 2 z) mapped as ToB maps points: where A's cross-section
  // plane lies in B.
  double AxisToB(int axis, double position_a) const;
};

CompareSpace MakeCompareSpace(const client::ExperimentMetadata& a, const client::ExperimentMetadata& b,
                              const CompareOptions& options);

// A's pose as B's: the eye mapped (CompareSpace::ToB), the look-at point as far ahead of it in
// B's metres (scaled along with the tunnel's length) in the same direction, the same up and field
// of view.
client::CameraPose MapPoseToB(const client::CameraPose& a, const CompareSpace& space);

}  // namespace ts::viewer
