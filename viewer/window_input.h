// The window's keyboard and mouse: what the GLFW callbacks saw since the last frame (PendingInput),
// the camera moved by the keys held (polled each frame), and the playback commands of the keys
// pressed. Keys and clicks that Dear ImGui takes (a text field, a panel under the cursor) are left
// to it.
//
// Ownership: the window's user pointer refers to the caller's PendingInput, which must outlive the
// window's callbacks. Not thread-safe: GLFW calls back on the main thread, in glfwPollEvents.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ts/client/scene_client.h"
#include "ts/render/camera.h"
#include "viewpoint_panel.h"

struct GLFWwindow;

namespace ts::viewer {

// Key presses and clicks that act once (held keys are polled each frame).
struct PendingInput {
  bool toggle_play = false, rewind = false, loop = false, real_time = false;
  bool go_live = false;  // End: ride a live experiment's newest data
  int speed_steps = 0;  // doublings (+) and halvings (-)
  int step = 0;         // keyframes
  bool screenshot = false, toggle_recording = false, toggle_keys = false;
  bool toggle_markers = false;  // M: the distance markers
  bool toggle_sensor_marks = false;  // N: the sensors marked in the tunnel
  bool toggle_analysis = false;  // V: realistic or analysis view
  bool toggle_uncertainty = false;  // U: the uncertainty view
  bool toggle_front = false;        // X: the smoke front's x–t panel
  bool toggle_history = false;      // H: the clicked point's history
  std::optional<glm::dvec2> click;  // window coordinates
  bool looking = false;
  glm::dvec2 last_cursor{0.0};
  glm::dvec2 look_delta{0.0};
  ViewpointActions viewpoint;  // Ctrl+digit, digit, K, J
};

// Points the window's user pointer at `input` and installs the key, mouse button and cursor
// callbacks that fill it.
void InstallInputCallbacks(GLFWwindow* window, PendingInput& input);

// Moves `camera` by the keys held for `dt` seconds. `scale`: the tunnel's LengthScale, so that a
// model tunnel is walked through at its scaled pace.
void MoveCamera(GLFWwindow* window, render::Camera& camera, float dt, float scale);

// The playback commands of this frame's keys, in the order they apply.
// Clears the presses it used; `moved_time` is set when one of them moves the clock (rewind, step,
// going live). Going live comes last: every other command leaves the live edge.
std::vector<client::PlaybackCommand> KeyCommands(PendingInput& in, const client::PlaybackState& state,
                                                 bool* moved_time);

}  // namespace ts::viewer
