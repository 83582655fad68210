// A first-person camera in tunnel coordinates (x along the tunnel, y across, z up; metres), with
// the seed's controls: move forward and back along the heading, turn left and right, move up and
// down. Plain value, no shared state.
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace ts::render {

class Camera {
 public:
  // A camera at `eye` looking at `target`. REQUIRES: eye != target.
  static Camera LookingAt(const glm::vec3& eye, const glm::vec3& target);

  glm::mat4 View() const;
  // Perspective projection for a viewport of `aspect` = width / height, or the override when one
  // is set (then `aspect` is not used).
  glm::mat4 Projection(float aspect) const;
  // A projection to use instead of the symmetric perspective, e.g. one tile's off-axis frustum of a
  // video wall (nullopt: back to the perspective).
  void set_projection_override(const std::optional<glm::mat4>& projection) { projection_override_ = projection; }

  // Moves along the heading, kept horizontal so that walking stays at the same height.
  void MoveForward(float metres);
  // Turns to the left for positive angles (about +z).
  void Turn(float radians);
  void MoveUp(float metres);

  const glm::vec3& position() const { return position_; }
  glm::vec3 Forward() const;
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }

  void set_clip(float near_m, float far_m) { near_m_ = near_m, far_m_ = far_m; }
  float near_m() const { return near_m_; }
  float far_m() const { return far_m_; }
  void set_fov_y(float radians) { fov_y_ = radians; }

 private:
  glm::vec3 position_{0.0f};
  float yaw_ = 0.0f;    // about +z, 0 looks along +x
  float pitch_ = 0.0f;  // above the horizon for positive angles
  float fov_y_ = 1.0f;  // about 57 degrees
  float near_m_ = 0.1f;
  float far_m_ = 2000.0f;
  std::optional<glm::mat4> projection_override_;
};

}  // namespace ts::render
