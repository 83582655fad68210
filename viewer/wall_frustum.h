// A video wall's geometry: COLS x ROWS screens of one size side by side, with `bezel` pixels hidden
// between neighbours, together show one picture. Each tile draws its part of the wall's one
// frustum (an off-axis, asymmetric frustum), so lines run straight across the joins and the bezel
// hides what lies behind it, as a window frame would. Pure maths on plain values, thread-safe.
#pragma once

#include <glm/glm.hpp>

namespace ts::viewer {

// A view frustum by its near-plane rectangle (metres at the near plane, as glm::frustum takes it).
struct Frustum {
  float left = -1, right = 1, bottom = -1, top = 1, near_m = 0.1f, far_m = 2000.0f;
};

struct WallLayout {
  int cols = 1, rows = 1;
  int tile_width = 1, tile_height = 1;  // pixels of each screen
  int bezel_px = 0;                     // hidden between two neighbouring screens, in screen pixels
};

// The whole wall's pixel size, bezels included.
glm::ivec2 WallPixels(const WallLayout& wall);

// The symmetric frustum of a vertical field of view `fov_y` (radians) for a viewport of `aspect`.
Frustum SymmetricFrustum(float fov_y, float aspect, float near_m, float far_m);

// The part of `full` (the frustum of the whole wall, bezels included) that tile (`col`, `row`)
// shows; tile (0, 0) is the top left. REQUIRES: 0 <= col < cols, 0 <= row < rows.
Frustum TileFrustum(const Frustum& full, const WallLayout& wall, int col, int row);

// The OpenGL projection matrix of `f` (glm::frustum).
glm::mat4 ProjectionMatrix(const Frustum& f);

}  // namespace ts::viewer
