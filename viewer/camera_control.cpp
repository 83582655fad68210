#include "camera_control.h"

#include <algorithm>
#include <cmath>

namespace ts::viewer {

float FarClip(const render::TunnelScene& scene) {
  return std::max(1000.0f * render::LengthScale(scene), 1.5f * scene.tunnel_size_m.x);
}

float NearClip(const render::TunnelScene& scene) { return 0.1f * render::LengthScale(scene); }

void Strafe(render::Camera& camera, float metres) {
  constexpr float kQuarterTurn = 1.5707963f;
  camera.Turn(-kQuarterTurn);
  camera.MoveForward(metres);
  camera.Turn(kQuarterTurn);
}

void Look(render::Camera& camera, float yaw, float pitch, float far_m) {
  const float near_m = camera.near_m();
  const float new_yaw = camera.yaw() + yaw;
  const float new_pitch = camera.pitch() + pitch;
  const glm::vec3 direction(std::cos(new_pitch) * std::cos(new_yaw), std::cos(new_pitch) * std::sin(new_yaw),
                            std::sin(new_pitch));
  camera = render::Camera::LookingAt(camera.position(), camera.position() + direction);
  camera.set_clip(near_m, far_m);
}

glm::vec3 ClickDirection(const render::Camera& camera, int width, int height, double px, double py) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 inverse = glm::inverse(camera.Projection(aspect) * camera.View());
  const float x = static_cast<float>(2.0 * px / width - 1.0);
  const float y = static_cast<float>(1.0 - 2.0 * py / height);  // pixel rows run down, NDC up
  glm::vec4 far_point = inverse * glm::vec4(x, y, 1.0f, 1.0f);
  // From the eye itself, not the near plane: the server's ray starts where the viewer stands.
  const glm::vec3 through = glm::vec3(far_point) / far_point.w;
  return glm::normalize(through - camera.position());
}

client::VisibilityRequest ClickRequest(const std::string& experiment, double time_s, const render::Camera& camera,
                                       int width, int height, double px, double py) {
  const glm::vec3 d = ClickDirection(camera, width, height, px, py);
  const glm::vec3& eye = camera.position();
  client::VisibilityRequest request;
  request.experiment = experiment;
  request.time_s = time_s;
  request.from_m = {eye.x, eye.y, eye.z};
  request.direction = {d.x, d.y, d.z};
  return request;
}

}  // namespace ts::viewer
