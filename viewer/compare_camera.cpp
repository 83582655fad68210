#include "compare_camera.h"

#include <glm/geometric.hpp>

namespace ts::viewer {
namespace {

glm::dvec3 Vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> Array(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Each tunnel's size with no zero side (a ratio of a degenerate one is 1).
glm::dvec3 Sides(const std::array<double, 3>& size) {
  glm::dvec3 s = Vec(size);
  for (int i = 0; i < 3; ++i) s[i] = s[i] > 0 ? s[i] : 1.0;
  return s;
}

}  // namespace

glm::dvec3 CompareSpace::ToB(const glm::dvec3& a) const {
  if (froude) return a * length_scale;
  return a / Sides(size_a) * Sides(size_b);
}

glm::dvec3 CompareSpace::ToA(const glm::dvec3& b) const {
  if (froude) return b / length_scale;
  return b / Sides(size_b) * Sides(size_a);
}

double CompareSpace::AxisToB(int axis, double position_a) const {
  glm::dvec3 p(0.0);
  p[axis] = position_a;
  return ToB(p)[axis];
}

CompareSpace MakeCompareSpace(const client::ExperimentMetadata& a, const client::ExperimentMetadata& b,
                              const CompareOptions& options) {
  CompareSpace space;
  space.size_a = a.tunnel_size_m;
  space.size_b = b.tunnel_size_m;
  space.froude = options.froude;
  const double n_a = a.scale_factor > 0 ? a.scale_factor : 1, n_b = b.scale_factor > 0 ? b.scale_factor : 1;
  space.length_scale = n_a / n_b;
  return space;
}

client::CameraPose MapPoseToB(const client::CameraPose& a, const CompareSpace& space) {
  client::CameraPose b = a;
  const glm::dvec3 eye_a = Vec(a.eye_m), ahead = Vec(a.look_at_m) - eye_a;
  const glm::dvec3 eye_b = space.ToB(eye_a);
  // How far ahead: scaled as lengths along the tunnel are, so that B's pose is B's size.
  const double stretch = space.froude ? space.length_scale : Sides(space.size_b).x / Sides(space.size_a).x;
  b.eye_m = Array(eye_b);
  b.look_at_m = Array(eye_b + ahead * stretch);
  return b;
}

}  // namespace ts::viewer
