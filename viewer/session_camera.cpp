#include "session_camera.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace ts::viewer {
namespace {

constexpr float kNearM = 0.1f;  // as every viewer camera (session.cpp, offscreen.cpp)

glm::vec3 ToVec3(const std::array<double, 3>& a) {
  return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}

std::array<double, 3> ToArray(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

client::CameraPose ToCameraPose(const render::Camera& camera) {
  client::CameraPose pose;
  pose.eye_m = ToArray(camera.position());
  pose.look_at_m = ToArray(camera.position() + kLookAtDistance * camera.Forward());
  pose.up = {0, 0, 1};
  pose.fov_y_deg = static_cast<double>(kViewerFovY) * 180.0 / glm::pi<double>();
  return pose;
}

render::Camera FromCameraPose(const client::CameraPose& pose, float far_m) {
  const glm::vec3 eye = ToVec3(pose.eye_m);
  glm::vec3 target = ToVec3(pose.look_at_m);
  if (target == eye) target = eye + glm::vec3(1.0f, 0.0f, 0.0f);
  render::Camera camera = render::Camera::LookingAt(eye, target);
  camera.set_clip(kNearM, far_m);
  if (pose.fov_y_deg > 0 && pose.fov_y_deg < 180) {
    camera.set_fov_y(static_cast<float>(pose.fov_y_deg * glm::pi<double>() / 180.0));
  }
  return camera;
}

render::Camera WallTileCamera(const client::CameraPose& pose, const WallLayout& wall, int col, int row, float far_m) {
  render::Camera camera = FromCameraPose(pose, far_m);
  const double fov_deg = pose.fov_y_deg > 0 && pose.fov_y_deg < 180 ? pose.fov_y_deg : 180.0 / glm::pi<double>();
  const glm::vec2 size(WallPixels(wall));
  const Frustum full =
      SymmetricFrustum(static_cast<float>(fov_deg * glm::pi<double>() / 180.0), size.x / size.y, kNearM, far_m);
  camera.set_projection_override(ProjectionMatrix(TileFrustum(full, wall, col, row)));
  return camera;
}

bool PoseMoved(const client::CameraPose& a, const client::CameraPose& b, double metres) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(a.eye_m[i] - b.eye_m[i]) > metres || std::abs(a.look_at_m[i] - b.look_at_m[i]) > metres) return true;
  }
  return a.fov_y_deg != b.fov_y_deg;
}

}  // namespace ts::viewer
