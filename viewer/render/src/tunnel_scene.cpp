#include "ts/render/tunnel_scene.h"

#include <algorithm>
#include <cmath>

namespace ts::render {

float LengthScale(const TunnelScene& scene) {
  constexpr float kFullScaleHeightM = 5.0f;
  const float h = scene.tunnel_size_m.z;
  return h > 0.0f ? std::min(1.0f, h / kFullScaleHeightM) : 1.0f;
}

glm::vec3 FireLightPosition(const TunnelScene& scene) {
  // A metre above the fire box at full scale, but never above the ceiling.
  const float above = std::min(scene.fire_size_m.z + LengthScale(scene), 0.9f * scene.tunnel_size_m.z);
  return scene.fire_base_centre_m + glm::vec3(0.0f, 0.0f, std::max(above, scene.fire_size_m.z));
}

std::vector<glm::vec3> LampPositions(const TunnelScene& scene) {
  const float length = scene.tunnel_size_m.x;
  const float s = LengthScale(scene);
  const int count = std::clamp(static_cast<int>(std::lround(length / (30.0f * s))), 4, kMaxLamps);
  const float spacing = length / static_cast<float>(count);
  std::vector<glm::vec3> lamps;
  lamps.reserve(count);
  for (int i = 0; i < count; ++i) {
    // Centred in equal bays, so the first and last lamp sit half a bay in from the portals.
    lamps.emplace_back((static_cast<float>(i) + 0.5f) * spacing, 0.0f, scene.tunnel_size_m.z - 0.05f * s);
  }
  return lamps;
}

}  // namespace ts::render
