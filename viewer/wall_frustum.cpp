#include "wall_frustum.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace ts::viewer {

glm::ivec2 WallPixels(const WallLayout& wall) {
  return {wall.cols * wall.tile_width + (wall.cols - 1) * wall.bezel_px,
          wall.rows * wall.tile_height + (wall.rows - 1) * wall.bezel_px};
}

Frustum SymmetricFrustum(float fov_y, float aspect, float near_m, float far_m) {
  const float top = near_m * std::tan(0.5f * fov_y);
  return {-top * aspect, top * aspect, -top, top, near_m, far_m};
}

Frustum TileFrustum(const Frustum& full, const WallLayout& wall, int col, int row) {
  const glm::vec2 size(WallPixels(wall));
  // The tile's pixel rectangle on the wall, from the top left, as fractions of the wall.
  const float x0 = static_cast<float>(col * (wall.tile_width + wall.bezel_px)) / size.x;
  const float x1 = x0 + static_cast<float>(wall.tile_width) / size.x;
  const float y0 = static_cast<float>(row * (wall.tile_height + wall.bezel_px)) / size.y;
  const float y1 = y0 + static_cast<float>(wall.tile_height) / size.y;
  const float w = full.right - full.left, h = full.top - full.bottom;
  Frustum tile = full;
  tile.left = full.left + w * x0;
  tile.right = full.left + w * x1;
  tile.top = full.top - h * y0;  // rows count downwards, the frustum's y upwards
  tile.bottom = full.top - h * y1;
  return tile;
}

glm::mat4 ProjectionMatrix(const Frustum& f) {
  return glm::frustum(f.left, f.right, f.bottom, f.top, f.near_m, f.far_m);
}

}  // namespace ts::viewer
