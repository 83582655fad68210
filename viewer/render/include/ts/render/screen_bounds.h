// The pixels an axis-aligned box can cover on screen: where the volume layer has anything to put
// over the picture (VolumeLayer::End scissors its composite to it). Pure; thread-safe.
#pragma once

#include <glm/glm.hpp>

#include "ts/render/renderer.h"

namespace ts::render {

// The smallest rectangle of a width x height picture holding the projection of the box [lo, hi]
// through `view_projection`, grown by `margin` pixels on each side and clipped to the picture;
// the whole picture when any corner is not in front of the camera (w at or below 1e-4: the box
// reaches behind it, where a projection says nothing). A width or height of 0: nothing shows.
PixelRect ScreenBoundsOfBox(const glm::mat4& view_projection, const glm::vec3& lo, const glm::vec3& hi, int width,
                            int height, int margin);

}  // namespace ts::render
