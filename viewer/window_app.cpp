#include "window_app.h"

#include <algorithm>
#include <chrono>
#include <memory>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "gl_context.h"
#include "keyframe_fetcher.h"
#include "playback.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"

namespace ts::viewer {
namespace {

constexpr float kWalkSpeed = 8.0f;    // m/s; Shift runs four times faster
constexpr float kTurnSpeed = 1.2f;    // rad/s
constexpr float kClimbSpeed = 3.0f;   // m/s

// Key presses that act once (the held keys are polled each frame).
struct PendingKeys {
  bool toggle_play = false;
  int speed_steps = 0;  // doublings (+) and halvings (-) of the playback speed
};

void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action != GLFW_PRESS) return;
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureKeyboard) return;
  auto* pending = static_cast<PendingKeys*>(glfwGetWindowUserPointer(window));
  if (key == GLFW_KEY_SPACE) pending->toggle_play = true;
  if (key == GLFW_KEY_KP_ADD || key == GLFW_KEY_EQUAL) pending->speed_steps += 1;
  if (key == GLFW_KEY_KP_SUBTRACT || key == GLFW_KEY_MINUS) pending->speed_steps -= 1;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

void MoveCamera(GLFWwindow* window, render::Camera& camera, float dt) {
  auto held = [window](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
  const float run = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT) ? 4.0f : 1.0f;
  if (held(GLFW_KEY_UP)) camera.MoveForward(kWalkSpeed * run * dt);
  if (held(GLFW_KEY_DOWN)) camera.MoveForward(-kWalkSpeed * run * dt);
  if (held(GLFW_KEY_LEFT)) camera.Turn(kTurnSpeed * dt);
  if (held(GLFW_KEY_RIGHT)) camera.Turn(-kTurnSpeed * dt);
  if (held(GLFW_KEY_PAGE_UP)) camera.MoveUp(kClimbSpeed * run * dt);
  if (held(GLFW_KEY_PAGE_DOWN)) camera.MoveUp(-kClimbSpeed * run * dt);
}

// The keyframe pair on the GPU, by the times it was asked for.
struct ShownKeyframes {
  std::shared_ptr<const render::TemperatureGrid> before, after;
  double before_s = 0, after_s = 0;
};

class HudGuard {
 public:
  explicit HudGuard(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the viewer runs
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains the viewer's own key callback
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~HudGuard() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  HudGuard(const HudGuard&) = delete;
  HudGuard& operator=(const HudGuard&) = delete;
};

void DrawHud(const Session& session, const PlaybackClock& clock, const render::Camera& camera, double frame_ms,
             bool has_keyframes, const std::string& error) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::Begin("tunnelsight", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const auto& m = session.metadata;
  ImGui::TextUnformatted(m.title.empty() ? m.name.c_str() : m.title.c_str());
  ImGui::Text("time %.1f s  (%.0f .. %.0f s)", clock.time_s(), m.start_time_s, m.end_time_s);
  ImGui::Text("speed %gx  %s", clock.speed(), clock.playing() ? "playing" : "paused (space plays)");
  ImGui::Text("frame %.1f ms", frame_ms);
  const glm::vec3& p = camera.position();
  ImGui::Text("camera x %.1f  y %.1f  z %.1f m", p.x, p.y, p.z);
  if (!has_keyframes) ImGui::TextUnformatted("loading keyframes ...");
  if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", error.c_str());
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace

Status RunWindow(Session& session, const ViewerOptions& options) {
  const auto& m = session.metadata;
  auto context = CreateWindowContext(options.width, options.height,
                                     "tunnelsight - " + (m.title.empty() ? m.name : m.title), /*visible=*/true);
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  glfwSwapInterval(1);
  PendingKeys pending;
  glfwSetWindowUserPointer(window, &pending);
  glfwSetKeyCallback(window, OnKey);

  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  HudGuard hud(window);
  auto scene = render::Scene::Create(**renderer, session.scene);
  if (!scene.ok()) return scene.status();

  render::Camera camera = InitialCamera(options, session.scene);
  PlaybackClock clock(m.start_time_s, m.end_time_s);
  if (options.time_s) clock.Seek(*options.time_s);
  KeyframeFetcher fetcher(session.host, session.port, m);
  ShownKeyframes shown;
  const auto& times = m.keyframe_times_s;
  std::string error;

  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  double frame_ms = 0;
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_ms = frame_ms == 0 ? dt * 1000.0 : 0.9 * frame_ms + 0.1 * dt * 1000.0;

    if (!ImGui::GetIO().WantCaptureKeyboard) MoveCamera(window, camera, static_cast<float>(dt));
    if (pending.toggle_play) clock.TogglePlaying();
    for (; pending.speed_steps > 0; --pending.speed_steps) clock.set_speed(clock.speed() * 2.0);
    for (; pending.speed_steps < 0; ++pending.speed_steps) clock.set_speed(clock.speed() / 2.0);
    pending.toggle_play = false;
    clock.Advance(dt);

    if (auto pair = Bracket(times, clock.time_s())) {
      // The pair around now, then the next keyframe so that crossing into it does not stall.
      const std::size_t next = std::min(pair->after + 1, times.size() - 1);
      fetcher.Want({times[pair->before], times[pair->after], times[next]});
      auto before = fetcher.Get(times[pair->before]);
      auto after = fetcher.Get(times[pair->after]);
      if (before && after && (before != shown.before || after != shown.after)) {
        Status bound = (*scene)->SetKeyframes(*before, *after);
        if (!bound.ok()) return bound;
        shown = {before, after, times[pair->before], times[pair->after]};
      }
    }
    error = fetcher.last_error();

    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width > 0 && height > 0) {
      (*renderer)->BindWindow(width, height);
      // Until the new pair arrives the old one is held at its nearest end.
      const float mix = MixBetween(shown.before_s, shown.after_s, clock.time_s());
      Status drawn = (*scene)->Draw(camera, static_cast<float>(width) / static_cast<float>(height), mix,
                                    static_cast<float>(clock.time_s()));
      if (!drawn.ok()) return drawn;
      DrawHud(session, clock, camera, frame_ms, (*scene)->has_keyframes(), error);
    }
    glfwSwapBuffers(window);
  }
  return Status::Ok();
}

}  // namespace ts::viewer
