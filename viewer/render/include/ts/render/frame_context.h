// The per-frame values every scene piece draws with. Plain value.
#pragma once

#include <glm/glm.hpp>

namespace ts::render {

struct FrameContext {
  glm::mat4 view_projection{1.0f};
  glm::vec3 camera_position{0.0f};
  float time_s = 0.0f;     // playback time: animates flames and smoke texture
  float fire_glow = 0.0f;  // 0 (cold) .. 1 (burning): lights the tunnel and the fire box
};

}  // namespace ts::render
