// The viewer's camera moves beyond render::Camera's own (forward, turn, up): stepping sideways,
// looking up and down with the mouse, and the ray through a clicked pixel. Pure functions on plain
// values, thread-safe.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "ts/client/client.h"
#include "ts/render/camera.h"
#include "ts/render/tunnel_scene.h"

namespace ts::viewer {

// The far clipping distance every viewer camera uses: the whole tunnel and some.
float FarClip(const render::TunnelScene& scene);
// The near one: 0.1 m at full scale, times the tunnel's LengthScale (a model's walls are close).
float NearClip(const render::TunnelScene& scene);

// Moves `camera` sideways, to its right for positive metres, level.
void Strafe(render::Camera& camera, float metres);

// Turns left by `yaw` and tilts up by `pitch` radians (held off the vertical, as LookingAt does),
// keeping the camera's near clipping distance.
void Look(render::Camera& camera, float yaw, float pitch, float far_m);

// The unit direction from the camera through pixel (`px`, `py`) of a `width` x `height` viewport:
// pixels from the top left, (0.5, 0.5) the centre of the first one. It projects back onto that
// pixel through camera.View() and camera.Projection(width / height).
glm::vec3 ClickDirection(const render::Camera& camera, int width, int height, double px, double py);

// The VisibilityRequest a click sends: from the camera's eye in ClickDirection, at `time_s`.
client::VisibilityRequest ClickRequest(const std::string& experiment, double time_s, const render::Camera& camera,
                                       int width, int height, double px, double py);

}  // namespace ts::viewer
