#include "ts/render/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace ts::render {
namespace {

constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};
// Keeps the view direction off the vertical, where lookAt degenerates.
constexpr float kMaxPitch = 1.5f;

}  // namespace

Camera Camera::LookingAt(const glm::vec3& eye, const glm::vec3& target) {
  Camera camera;
  camera.position_ = eye;
  glm::vec3 d = target - eye;
  camera.yaw_ = std::atan2(d.y, d.x);
  camera.pitch_ = glm::clamp(std::atan2(d.z, std::hypot(d.x, d.y)), -kMaxPitch, kMaxPitch);
  return camera;
}

glm::vec3 Camera::Forward() const {
  return {std::cos(pitch_) * std::cos(yaw_), std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_)};
}

glm::mat4 Camera::View() const { return glm::lookAt(position_, position_ + Forward(), kUp); }

glm::mat4 Camera::Projection(float aspect) const {
  if (projection_override_) return *projection_override_;
  return glm::perspective(fov_y_, aspect, near_m_, far_m_);
}

void Camera::MoveForward(float metres) {
  position_ += metres * glm::vec3(std::cos(yaw_), std::sin(yaw_), 0.0f);
}

void Camera::Turn(float radians) { yaw_ += radians; }

void Camera::MoveUp(float metres) { position_.z += metres; }

}  // namespace ts::render
