// Between a shared session's presenter camera (client::CameraPose: eye, look-at, vertical field of
// view in degrees) and the viewer's render::Camera, and a wall tile's camera: the presenter's view
// with the tile's part of the wall's frustum (wall_frustum.h). Pure functions, thread-safe.
#pragma once

#include <glm/glm.hpp>

#include "ts/client/scene_client.h"
#include "ts/render/camera.h"
#include "wall_frustum.h"

namespace ts::viewer {

// The vertical field of view every viewer camera uses (render::Camera's default), in radians.
inline constexpr float kViewerFovY = 1.0f;
// How far ahead of the eye the published look-at point lies: any point on the view line would do.
inline constexpr float kLookAtDistance = 10.0f;

// The pose a lead publishes for `camera` (z up, kViewerFovY).
client::CameraPose ToCameraPose(const render::Camera& camera);

// The camera of `pose` (its up vector is not used: viewer cameras keep z up), clipped at `far_m`.
// A pose whose eye equals its look-at looks along +x.
render::Camera FromCameraPose(const client::CameraPose& pose, float far_m);

// Tile (`col`, `row`) of `wall` showing `pose`: FromCameraPose with the tile's off-axis projection
// of the wall's frustum (pose.fov_y_deg over the whole wall's height, bezels included).
render::Camera WallTileCamera(const client::CameraPose& pose, const WallLayout& wall, int col, int row, float far_m);

// Whether two poses differ by more than `metres` in eye or look-at, or in field of view.
bool PoseMoved(const client::CameraPose& a, const client::CameraPose& b, double metres = 1e-4);

}  // namespace ts::viewer
