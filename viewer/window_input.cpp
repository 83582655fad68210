#include "window_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "camera_control.h"
#include "playback.h"

namespace ts::viewer {
namespace {

constexpr float kWalkSpeed = 8.0f;   // m/s; Shift runs four times faster
constexpr float kTurnSpeed = 1.2f;   // rad/s
constexpr float kClimbSpeed = 3.0f;  // m/s

PendingInput& Input(GLFWwindow* window) { return *static_cast<PendingInput*>(glfwGetWindowUserPointer(window)); }

void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS) return;
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureKeyboard) return;
  PendingInput& in = Input(window);
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    ((mods & GLFW_MOD_CONTROL) != 0 ? in.viewpoint.save_slot : in.viewpoint.recall_slot) = key - GLFW_KEY_1 + 1;
    return;
  }
  switch (key) {
    case GLFW_KEY_SPACE: in.toggle_play = true; break;
    case GLFW_KEY_KP_ADD: case GLFW_KEY_EQUAL: in.speed_steps += 1; break;
    case GLFW_KEY_KP_SUBTRACT: case GLFW_KEY_MINUS: in.speed_steps -= 1; break;
    case GLFW_KEY_BACKSPACE: in.rewind = true; break;
    case GLFW_KEY_COMMA: in.step -= 1; break;
    case GLFW_KEY_PERIOD: in.step += 1; break;
    case GLFW_KEY_L: in.loop = true; break;
    case GLFW_KEY_T: in.real_time = true; break;
    case GLFW_KEY_END:
      in.go_live = true;
      break;
    case GLFW_KEY_F12: in.screenshot = true; break;
    case GLFW_KEY_R: in.toggle_recording = true; break;
    case GLFW_KEY_F1: in.toggle_keys = true; break;
    case GLFW_KEY_M: in.toggle_markers = true; break;
    case GLFW_KEY_N: in.toggle_sensor_marks = true; break;
    case GLFW_KEY_V: in.toggle_analysis = true; break;
    case GLFW_KEY_U: in.toggle_uncertainty = true; break;
    case GLFW_KEY_X:
      in.toggle_front = true;
      break;
    case GLFW_KEY_H:
      in.toggle_history = true;
      break;
    case GLFW_KEY_K: in.viewpoint.add_tour_key = true; break;
    case GLFW_KEY_J: in.viewpoint.write_tour = true; break;
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    default: break;
  }
}

void OnMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) return;
  PendingInput& in = Input(window);
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS) in.click = glm::dvec2(x, y);
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    in.looking = action == GLFW_PRESS;
    in.last_cursor = glm::dvec2(x, y);
  }
}

void OnCursor(GLFWwindow* window, double x, double y) {
  PendingInput& in = Input(window);
  if (!in.looking) return;
  in.look_delta += glm::dvec2(x, y) - in.last_cursor;
  in.last_cursor = glm::dvec2(x, y);
}

}  // namespace

void InstallInputCallbacks(GLFWwindow* window, PendingInput& input) {
  glfwSetWindowUserPointer(window, &input);
  glfwSetKeyCallback(window, OnKey);
  glfwSetMouseButtonCallback(window, OnMouseButton);
  glfwSetCursorPosCallback(window, OnCursor);
}

void MoveCamera(GLFWwindow* window, render::Camera& camera, float dt, float scale) {
  auto held = [window](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
  const float run = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT) ? 4.0f : 1.0f;
  const float walk = kWalkSpeed * scale * run * dt, climb = kClimbSpeed * scale * run * dt;
  if (held(GLFW_KEY_UP) || held(GLFW_KEY_W)) camera.MoveForward(walk);
  if (held(GLFW_KEY_DOWN) || held(GLFW_KEY_S)) camera.MoveForward(-walk);
  if (held(GLFW_KEY_A)) Strafe(camera, -walk);
  if (held(GLFW_KEY_D)) Strafe(camera, walk);
  if (held(GLFW_KEY_LEFT)) camera.Turn(kTurnSpeed * dt);
  if (held(GLFW_KEY_RIGHT)) camera.Turn(-kTurnSpeed * dt);
  if (held(GLFW_KEY_PAGE_UP) || held(GLFW_KEY_E)) camera.MoveUp(climb);
  if (held(GLFW_KEY_PAGE_DOWN) || held(GLFW_KEY_Q)) camera.MoveUp(-climb);
}

std::vector<client::PlaybackCommand> KeyCommands(PendingInput& in, const client::PlaybackState& state,
                                                 bool* moved_time) {
  std::vector<client::PlaybackCommand> commands;
  if (in.toggle_play) commands.push_back(state.playing ? client::PlaybackCommand::Pause() : client::PlaybackCommand::Play());
  if (in.speed_steps != 0) commands.push_back(client::PlaybackCommand::Speed(StepSpeed(state.speed, in.speed_steps)));
  if (in.rewind) {
    commands.push_back(client::PlaybackCommand::Speed(-state.speed));
    *moved_time = true;
  }
  if (in.step != 0) {
    commands.push_back(client::PlaybackCommand::Step(in.step));
    *moved_time = true;
  }
  if (in.loop) commands.push_back(client::PlaybackCommand::Loop(!state.loop));
  if (in.real_time) commands.push_back(client::PlaybackCommand::RealTime());
  if (in.go_live) {
    commands.push_back(client::PlaybackCommand::GoLive());
    *moved_time = true;
  }
  in.toggle_play = in.rewind = in.loop = in.real_time = in.go_live = false;
  in.speed_steps = in.step = 0;
  return commands;
}

}  // namespace ts::viewer
