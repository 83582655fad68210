#include "compare_window.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "camera_control.h"
#include "compare_follow.h"
#include "compare_hud.h"
#include "compare_plan.h"
#include "compare_sensor.h"
#include "convert.h"
#include "difference_request.h"
#include "difference_worker.h"
#include "effects_panel.h"
#include "gl_context.h"
#include "hud.h"
#include "imgui_window.h"
#include "panel_layout.h"
#include "panels.h"
#include "section_spec.h"
#include "sensor_panel.h"
#include "session_camera.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/tunnel_scene.h"
#include "window_input.h"

namespace ts::viewer {
namespace {

constexpr float kMouseLook = 0.003f;  // rad per pixel of drag, as the single view

// A key's press, once (held keys repeat nothing).
class KeyPress {
 public:
  explicit KeyPress(int key) : key_(key) {}
  bool Pressed(GLFWwindow* window) {
    const bool down = glfwGetKey(window, key_) == GLFW_PRESS;
    const bool pressed = down && !down_;
    down_ = down;
    return pressed;
  }

 private:
  int key_;
  bool down_ = false;
};

HalfBox Scaled(const HalfBox& b, float sx, float sy) {
  return {static_cast<int>(static_cast<float>(b.x) * sx), static_cast<int>(static_cast<float>(b.y) * sy),
          static_cast<int>(static_cast<float>(b.width) * sx), static_cast<int>(static_cast<float>(b.height) * sy)};
}

void ConfigureScenes(SplitFrames& f, const EffectsChoice& effects) {
  for (Half half : {Half::kA, Half::kB}) {
    f.scene(half).set_options(effects.options);
    f.scene(half).set_particles_enabled(effects.particles);
  }
}

// Both halves' sensors when the marks are on (A's pick highlighted); else only A's pick.
Status MarkSensors(SplitFrames& f, const EffectsChoice& effects, const SensorPanel& panel,
                   const client::ExperimentMetadata& b) {
  const int picked = panel.picked();
  if (effects.sensor_marks) {
    TS_RETURN_IF_ERROR(f.scene(Half::kA).SetSensors(panel.Positions(), picked));
    return f.scene(Half::kB).SetSensors(SensorPositions(b.sensors), -1);
  }
  std::vector<glm::vec3> shown;
  if (picked >= 0) shown.push_back(panel.Positions()[static_cast<std::size_t>(picked)]);
  TS_RETURN_IF_ERROR(f.scene(Half::kA).SetSensors(shown, shown.empty() ? -1 : 0));
  return f.scene(Half::kB).SetSensors({}, -1);
}

// The cross-section on both halves: A's as asked, B's on the plane mapped into its tunnel.
Status ShowSections(Session& a, CompareSession& b, SplitFrames& f, const std::optional<SectionOption>& section,
                    const UncertaintyOption& uncertainty) {
  const std::optional<SectionOption> in_b = SectionInB(section, b.space);
  TS_RETURN_IF_ERROR(a.stream->ShowFields(SectionFields(section, uncertainty)));
  TS_RETURN_IF_ERROR(b.stream->ShowFields(SectionFields(in_b, uncertainty)));
  f.drawer(Half::kA).WantSection(section ? std::optional(ToCrossSection(*section, uncertainty)) : std::nullopt);
  f.drawer(Half::kB).WantSection(in_b ? std::optional(ToCrossSection(*in_b, uncertainty)) : std::nullopt);
  return Status::Ok();
}

}  // namespace

Status RunCompareWindow(Session& a, CompareSession& b, const ViewerOptions& options) {
  const auto& m = a.metadata;
  auto context =
      CreateWindowContext(options.width, options.height,
                          "tunnelsight - " + m.name + " (A) vs " + b.metadata.name + " (B)", /*visible=*/true);
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  glfwSwapInterval(1);
  PendingInput input;
  InstallInputCallbacks(window, input);
  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  const float ui_scale = ContentScale(window);
  ImGuiGuard imgui(window, ui_scale);
  auto frames = SplitFrames::Create(**renderer, a.scene, b.scene);
  if (!frames.ok()) return frames.status();
  SplitFrames& f = **frames;
  EffectsChoice effects{RenderOptionsOf(options), true, SensorMarksShown(options.sensor_marks, m.sensors.size())};
  ConfigureScenes(f, effects);
  SensorPanel sensor_panel(a.host, a.port, a.tls, m.name, m.sensors);
  SensorComparison sensor_compare(a.host, a.port, a.tls, m.name, b.metadata.name, options.compare);
  std::string error, b_error;
  if (options.compare.sensor) {
    const int index = SensorIndex(m.sensors, *options.compare.sensor);
    if (index < 0) error = "--compare-sensor " + *options.compare.sensor + ": " + m.name + " has no such sensor";
    sensor_panel.Pick(index);
  }
  TS_RETURN_IF_ERROR(MarkSensors(f, effects, sensor_panel, b.metadata));
  DifferenceWorker difference(a.host, a.port, a.tls);
  std::optional<client::DifferenceRequest> difference_asked;
  // Asked again after a second of A's time at most (kDifferenceEvery of wall time apart).
  const double difference_step_s = std::min(1.0, FollowTolerance(m.keyframe_times_s));

  SceneStream& stream = *a.stream;
  if (!stream.session() || stream.leading()) TS_RETURN_IF_ERROR(stream.Control(client::PlaybackCommand::Play()));
  std::optional<SectionOption> section = options.section;
  UncertaintyOption uncertainty = options.uncertainty;
  TS_RETURN_IF_ERROR(ShowSections(a, b, f, section, uncertainty));

  render::Camera camera = InitialCamera(options, a.scene);
  const float far_m = FarClip(a.scene);
  const float length_scale = render::LengthScale(a.scene);
  CompareSplit split = options.compare.split;
  bool difference_on = options.compare.difference;
  KeyPress split_key(GLFW_KEY_G), difference_key(GLFW_KEY_D);
  bool show_keys = false;
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now(), difference_at = last;
  double frame_ms = 0;
  HudActions hud_actions;
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_ms = frame_ms == 0 ? dt * 1000.0 : 0.9 * frame_ms + 0.1 * dt * 1000.0;
    const bool typing = ImGui::GetIO().WantCaptureKeyboard;
    const bool ctrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    if (!typing && !ctrl) MoveCamera(window, camera, static_cast<float>(dt), length_scale);  // Ctrl+D is no step
    if (input.look_delta != glm::dvec2(0.0)) {
      Look(camera, static_cast<float>(-input.look_delta.x * kMouseLook),
           static_cast<float>(-input.look_delta.y * kMouseLook), far_m);
      input.look_delta = glm::dvec2(0.0);
    }
    if (split_key.Pressed(window) && !typing)
      split = split == CompareSplit::kSide ? CompareSplit::kStacked : CompareSplit::kSide;
    if (difference_key.Pressed(window) && ctrl && !typing) difference_on = !difference_on;

    const HudActions clicked = std::exchange(hud_actions, HudActions{});
    bool moved_time = clicked.moved_time;
    std::vector<client::PlaybackCommand> commands = KeyCommands(input, stream.playback(), &moved_time);
    commands.insert(commands.begin(), clicked.commands.begin(), clicked.commands.end());
    input.viewpoint = {};
    input.click.reset();  // the split view asks no visibility (yet)
    input.screenshot = input.toggle_recording = false;
    const bool follower = stream.session() && !stream.leading();
    if (follower) commands.clear();
    for (const auto& command : commands) {
      if (Status s = stream.Control(command); !s.ok()) error = s.message();
    }
    if (clicked.section) section = *clicked.section;
    std::optional<UncertaintyOption> asked_uncertainty = clicked.uncertainty;
    if (std::exchange(input.toggle_uncertainty, false)) {
      asked_uncertainty = asked_uncertainty.value_or(uncertainty);
      asked_uncertainty->on = !asked_uncertainty->on;
    }
    if (asked_uncertainty) uncertainty = *asked_uncertainty;
    if (clicked.section || asked_uncertainty) TS_RETURN_IF_ERROR(ShowSections(a, b, f, section, uncertainty));
    if (clicked.toggle_keys || std::exchange(input.toggle_keys, false)) show_keys = !show_keys;
    if (std::exchange(input.toggle_markers, false)) {
      effects.options.markers = !effects.options.markers;
      ConfigureScenes(f, effects);
    }
    if (std::exchange(input.toggle_analysis, false)) {
      effects.options.analysis = !effects.options.analysis;
      ConfigureScenes(f, effects);
    }
    if (std::exchange(input.toggle_sensor_marks, false)) {
      effects.sensor_marks = !effects.sensor_marks;
      TS_RETURN_IF_ERROR(MarkSensors(f, effects, sensor_panel, b.metadata));
    }

    const double t_a = stream.TimeNow();
    b_error.clear();
    if (Status s = FollowA(b, stream.playback(), t_a); !s.ok()) b_error = s.message();
    if (!b.stream->last_error().empty()) b_error = b.stream->last_error();
    if (!b.stream->lost_note().empty()) b_error = b.stream->lost_note();
    if (Status s = stream.PublishCamera(ToCameraPose(camera)); !s.ok()) error = s.message();
    if (!stream.last_error().empty()) error = stream.last_error();
    if (difference_on && section) {
      client::DifferenceRequest request = MakeDifferenceRequest(
          m.name, b.metadata.name, *section, b.clock.SinceIgnitionA(t_a), options.compare, m.tunnel_size_m);
      if (DifferenceDue(difference_asked, request, std::chrono::duration<double>(now - difference_at).count(),
                        difference_step_s)) {
        difference.Ask(request);
        difference_asked = std::move(request);
        difference_at = now;
      }
    }

    int width = 0, height = 0, window_w = 0, window_h = 0;
    glfwGetFramebufferSize(window, &width, &height);
    glfwGetWindowSize(window, &window_w, &window_h);
    if (width >= 2 && height >= 2 && window_w > 0 && window_h > 0) {
      const PicturePlan plan = PlanPicture(options, a, b, width, height, split, camera);
      TS_RETURN_IF_ERROR(f.Layout(width, height, plan.boxes, /*offscreen=*/false));
      auto bound = f.Draw(Half::kA, stream, t_a, plan.camera_a);
      if (!bound.ok()) return bound.status();
      auto bound_b = f.Draw(Half::kB, *b.stream, b.clock.ShownTimeB(t_a), plan.camera_b);
      if (!bound_b.ok()) return bound_b.status();
      TS_RETURN_IF_ERROR(f.Compose());

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      HudView view;
      view.metadata = &m;
      view.playback = stream.playback();
      view.time_s = t_a;
      view.frame_ms = frame_ms;
      view.view_label = render::ViewLabel(f.scene(Half::kA).options());
      view.camera_m = camera.position();
      view.has_keyframes = *bound && *bound_b;
      view.error = error;
      view.show_keys = show_keys;
      view.view_projection = plan.camera_a.Projection(f.Aspect(Half::kA)) * plan.camera_a.View();
      view.width = window_w;
      view.height = window_h;
      view.section = section;
      view.colour_bar = f.scene(Half::kA).colour_bar();
      view.uncertainty = uncertainty;
      if (f.drawer(Half::kA).section()) view.hatch_legend = HatchLegend(*f.drawer(Half::kA).section());
      if (stream.session()) {
        view.session_note =
            "session " + stream.session()->name +
            (follower ? ": following its clock (its lead drives the timeline); B follows A" : ": leading; B follows A");
      }
      view.timeline_locked = follower;
      view.lost_note = stream.lost_note();
      view.option_error = a.checked.error;
      view.ui_scale = ui_scale;
      const Viewpoints none;
      const int picked_before = sensor_panel.picked();
      const PanelsDrawn drawn = DrawPanels(view, effects, sensor_panel, none, 0, "");
      hud_actions = drawn.hud;
      if (drawn.effects_changed) ConfigureScenes(f, effects);
      if (drawn.sensor_marks_changed || sensor_panel.picked() != picked_before) {
        TS_RETURN_IF_ERROR(MarkSensors(f, effects, sensor_panel, b.metadata));
      }
      const int picked = sensor_panel.picked();
      sensor_compare.Pick(picked >= 0 ? m.sensors[static_cast<std::size_t>(picked)].id : std::string());
      const PanelLayout layout = LayoutPanels(static_cast<float>(window_w), static_cast<float>(window_h), ui_scale);
      if (!show_keys && picked >= 0) {
        const float w = 420 * ui_scale, h = 300 * ui_scale;
        // First at the right of the middle under the labels; the user's to move from then on.
        ImGui::SetNextWindowPos(ImVec2(layout.right.x - layout.gap - w, 0.12f * static_cast<float>(window_h)),
                                ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_FirstUseEver);
        sensor_compare.Draw(b.clock.SinceIgnitionA(t_a), ui_scale);
      }
      const float sx = static_cast<float>(window_w) / static_cast<float>(width);
      const float sy = static_cast<float>(window_h) / static_cast<float>(height);
      CompareHudView hud;
      hud.a = &m;
      hud.b = &b.metadata;
      hud.clock = &b.clock;
      CompareOptions shown_compare = options.compare;
      shown_compare.split = split;
      hud.compare = &shown_compare;
      hud.t_a_s = t_a;
      hud.boxes = {Scaled(plan.boxes.a, sx, sy), Scaled(plan.boxes.b, sx, sy)};
      hud.width = window_w;
      hud.height = window_h;
      hud.ui_scale = ui_scale;
      hud.error = b_error;
      hud.difference_on = difference_on;
      hud.section = section;
      hud.difference = difference.answer();
      hud.difference_bottom = layout.timeline.y - layout.gap;
      hud.free_left = layout.status.x + layout.status.w + layout.gap;
      hud.free_right = layout.right.x - layout.gap;
      hud.movable = true;
      DrawCompareHud(hud);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    glfwSwapBuffers(window);
  }
  return Status::Ok();
}

Status RunCompareWall(Session& a, CompareSession& b, const ViewerOptions& options) {
  auto context = CreateWallContext("tunnelsight wall " + std::to_string(options.tile.x) + "," +
                                   std::to_string(options.tile.y) + " (compare)");
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  auto frames = SplitFrames::Create(**renderer, a.scene, b.scene);
  if (!frames.ok()) return frames.status();
  SplitFrames& f = **frames;
  ConfigureScenes(f, EffectsChoice{RenderOptionsOf(options), true, false});
  TS_RETURN_IF_ERROR(ShowSections(a, b, f, options.section, options.uncertainty));
  const render::Camera own = InitialCamera(options, a.scene);
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width >= 2 && height >= 2) {
      const double t_a = a.stream->TimeNow();
      (void)FollowA(b, a.stream->playback(), t_a);  // a wall shows no text: B catches up on the next frame
      const PicturePlan plan = PlanPicture(options, a, b, width, height, options.compare.split, own);
      TS_RETURN_IF_ERROR(f.Layout(width, height, plan.boxes, /*offscreen=*/false));
      if (plan.only != Half::kB) {
        auto drawn = f.Draw(Half::kA, *a.stream, t_a, plan.camera_a);
        if (!drawn.ok()) return drawn.status();
      }
      if (plan.only != Half::kA) {
        auto drawn = f.Draw(Half::kB, *b.stream, b.clock.ShownTimeB(t_a), plan.camera_b);
        if (!drawn.ok()) return drawn.status();
      }
      TS_RETURN_IF_ERROR(f.Compose(plan.only));
    }
    glfwSwapBuffers(window);
  }
  return Status::Ok();
}

}  // namespace ts::viewer
