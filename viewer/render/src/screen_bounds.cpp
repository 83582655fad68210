#include "ts/render/screen_bounds.h"

#include <algorithm>
#include <cmath>

namespace ts::render {

PixelRect ScreenBoundsOfBox(const glm::mat4& view_projection, const glm::vec3& lo, const glm::vec3& hi, int width,
                            int height, int margin) {
  const PixelRect whole{0, 0, width, height};
  float min_x = 1e30f, min_y = 1e30f, max_x = -1e30f, max_y = -1e30f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z, 1.0f);
    const glm::vec4 clip = view_projection * p;
    if (!(clip.w > 1e-4f)) return whole;
    const float sx = (clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(width);
    const float sy = (clip.y / clip.w * 0.5f + 0.5f) * static_cast<float>(height);
    min_x = std::min(min_x, sx), max_x = std::max(max_x, sx);
    min_y = std::min(min_y, sy), max_y = std::max(max_y, sy);
  }
  // Wholly beside the picture: nothing of it was drawn, so the margin has nothing to reach.
  if (max_x <= 0 || min_x >= static_cast<float>(width) || max_y <= 0 || min_y >= static_cast<float>(height)) {
    return {0, 0, 0, 0};
  }
  // Pixel bounds, clamped first in float so that a far-off corner cannot overflow an int.
  auto clamp_to = [](float v, int limit) { return static_cast<int>(std::clamp(v, 0.0f, static_cast<float>(limit))); };
  const int x0 = std::max(0, clamp_to(std::floor(min_x), width) - margin);
  const int y0 = std::max(0, clamp_to(std::floor(min_y), height) - margin);
  const int x1 = std::min(width, clamp_to(std::ceil(max_x), width) + margin);
  const int y1 = std::min(height, clamp_to(std::ceil(max_y), height) + margin);
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace ts::render
