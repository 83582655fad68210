#include "window_app.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "camera_control.h"
#include "effects_panel.h"
#include "gl_context.h"
#include "history_panel.h"
#include "hud.h"
#include "imgui_window.h"
#include "panels.h"
#include "playback.h"
#include "queries.h"
#include "readout_text.h"
#include "scene_drawer.h"
#include "sensor_panel.h"
#include "session_camera.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"
#include "ts/render/tunnel_scene.h"
#include "viewpoint_panel.h"
#include "walk.h"
#include "window_capture.h"
#include "window_input.h"
#include "window_viewpoints.h"
#include "xt_panel.h"
#include "xt_place.h"
#include "xt_queries.h"

namespace ts::viewer {
namespace {

constexpr float kMouseLook = 0.003f;   // rad per pixel of drag
constexpr double kDoseEvery = 2.0;     // s of wall time between dose requests
constexpr const char* kDefaultRecording = "var/record.mp4";

// The cross-section on the screen: as asked, in which uncertainty view, and the extra fields the
// stream carries for it.
struct ShownSection {
  std::optional<SectionOption> section;
  UncertaintyOption uncertainty;
  std::vector<std::string> fields;
};

// Switches the cross-section to `wanted` in `uncertainty`: the server is asked for other fields
// only when they change (UpdateScene: the field, and its error estimate in the uncertainty view);
// the plane and its hatching are the render library's.
Status ShowSection(SceneStream& stream, SceneDrawer& drawer, const std::optional<SectionOption>& wanted,
                   const UncertaintyOption& uncertainty, ShownSection& shown) {
  std::vector<std::string> fields = SectionFields(wanted, uncertainty);
  if (fields != shown.fields) TS_RETURN_IF_ERROR(stream.ShowFields(fields));
  drawer.WantSection(wanted ? std::optional(ToCrossSection(*wanted, uncertainty)) : std::nullopt);
  shown = {wanted, uncertainty, std::move(fields)};
  return Status::Ok();
}

}  // namespace

Status RunWindow(Session& session, const ViewerOptions& options) {
  const auto& m = session.metadata;
  auto context = CreateWindowContext(options.width, options.height,
                                     "tunnelsight - " + (m.title.empty() ? m.name : m.title), /*visible=*/true);
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  glfwSwapInterval(1);
  PendingInput input;
  InstallInputCallbacks(window, input);

  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  const float ui_scale = ContentScale(window);
  ImGuiGuard imgui(window, ui_scale);
  auto scene = render::Scene::Create(**renderer, session.scene);
  if (!scene.ok()) return scene.status();
  SceneDrawer drawer(**scene);
  EffectsChoice effects{RenderOptionsOf(options), true, SensorMarksShown(options.sensor_marks, m.sensors.size())};
  (*scene)->set_options(effects.options);
  SensorPanel sensor_panel(session.host, session.port, session.tls, m.name, m.sensors);
  // Every sensor when the marks are on; else only the picked one, so that a pick is still seen.
  auto mark_sensors = [&]() -> Status {
    if (effects.sensor_marks) return (*scene)->SetSensors(sensor_panel.Positions(), sensor_panel.picked());
    std::vector<glm::vec3> picked;
    if (sensor_panel.picked() >= 0) picked.push_back(sensor_panel.Positions()[static_cast<std::size_t>(sensor_panel.picked())]);
    return (*scene)->SetSensors(picked, picked.empty() ? -1 : 0);
  };
  TS_RETURN_IF_ERROR(mark_sensors());
  const float length_scale = render::LengthScale(session.scene);
  WindowCapture capture(**renderer, options.record.value_or(kDefaultRecording));
  QueryWorker queries(session.host, session.port, session.tls);
  // The analysis panels (issue 18) ask on their own thread: a front takes the server seconds.
  AnalysisWorker analysis(session.host, session.port, session.tls);
  XtPanel front_panel(analysis, m.name, m.ignition_s, options.front, TemperatureDisplayRange(m), ui_scale);
  HistoryPanel history_panel(analysis, m.name, m.ignition_s, ui_scale);
  std::uint64_t history_click = 0;  // the click whose point's history was last asked for
  XtActions xt_actions;             // last frame's click in the x–t panel
  WalkRecorder walk(session.scene.tunnel_size_m);
  SceneStream& stream = *session.stream;
  // A follower's clock is the session's: its lead plays it. --live rides the edge already
  // (OpenSession), and playing would leave it.
  if ((!stream.session() || stream.leading()) && !options.live) {
    TS_RETURN_IF_ERROR(stream.Control(client::PlaybackCommand::Play()));
  }
  ShownSection shown;
  shown.uncertainty = options.uncertainty;
  if (options.section) TS_RETURN_IF_ERROR(ShowSection(stream, drawer, options.section, options.uncertainty, shown));

  render::Camera camera = InitialCamera(options, session.scene);
  const float far_m = FarClip(session.scene), near_m = NearClip(session.scene);
  ViewpointBook book(options, m.name, kWindowOutputFolder);
  ViewpointActions panel_actions;
  bool show_keys = false;
  std::string error;
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  auto last_dose = last;
  std::uint64_t dose_version = 0;
  double frame_ms = 0;
  HudActions hud_actions;
  while (glfwWindowShouldClose(window) == GLFW_FALSE) {
    glfwPollEvents();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_ms = frame_ms == 0 ? dt * 1000.0 : 0.9 * frame_ms + 0.1 * dt * 1000.0;

    if (!ImGui::GetIO().WantCaptureKeyboard) MoveCamera(window, camera, static_cast<float>(dt), length_scale);
    if (input.look_delta != glm::dvec2(0.0)) {
      Look(camera, static_cast<float>(-input.look_delta.x * kMouseLook),
           static_cast<float>(-input.look_delta.y * kMouseLook), far_m);
      input.look_delta = glm::dvec2(0.0);
    }
    // The HUD's actions are last frame's clicks: used once, then cleared.
    const HudActions clicked = std::exchange(hud_actions, HudActions{});
    bool moved_time = clicked.moved_time;
    std::vector<client::PlaybackCommand> commands = KeyCommands(input, stream.playback(), &moved_time);
    commands.insert(commands.begin(), clicked.commands.begin(), clicked.commands.end());
    if (const XtActions xt = std::exchange(xt_actions, XtActions{}); xt.seek_s) {
      commands.push_back(client::PlaybackCommand::Seek(*xt.seek_s));
      moved_time = true;
      if (xt.camera_x_m) camera = CameraMovedToX(camera, *xt.camera_x_m);
    }
    if (std::exchange(input.toggle_front, false)) front_panel.Toggle();
    if (std::exchange(input.toggle_history, false)) history_panel.Toggle();
    const ViewpointActions asked = MergeActions(std::exchange(input.viewpoint, {}), std::exchange(panel_actions, {}));
    if (auto seek = book.Apply(asked, camera, stream.TimeNow(), near_m, far_m)) {
      commands.push_back(client::PlaybackCommand::Seek(*seek));
      moved_time = true;
    }
    // A follower's timeline shows the session's time; only its lead moves it.
    const bool follower = stream.session() && !stream.leading();
    if (follower) commands.clear();
    for (const auto& command : commands) {
      if (Status s = stream.Control(command); !s.ok()) error = s.message();
    }
    if (moved_time) walk.Restart();
    if (clicked.section) {
      TS_RETURN_IF_ERROR(ShowSection(stream, drawer, *clicked.section, shown.uncertainty, shown));
    }
    std::optional<UncertaintyOption> uncertainty = clicked.uncertainty;
    if (std::exchange(input.toggle_uncertainty, false)) {
      uncertainty = uncertainty.value_or(shown.uncertainty);
      uncertainty->on = !uncertainty->on;
    }
    if (uncertainty) TS_RETURN_IF_ERROR(ShowSection(stream, drawer, shown.section, *uncertainty, shown));
    if (clicked.toggle_keys || input.toggle_keys) show_keys = !show_keys;
    input.toggle_keys = false;
    if (std::exchange(input.toggle_markers, false)) {
      effects.options.markers = !effects.options.markers;
      (*scene)->set_options(effects.options);
    }
    if (std::exchange(input.toggle_sensor_marks, false)) {
      effects.sensor_marks = !effects.sensor_marks;
      TS_RETURN_IF_ERROR(mark_sensors());
    }
    if (std::exchange(input.toggle_analysis, false)) {
      effects.options.analysis = !effects.options.analysis;
      (*scene)->set_options(effects.options);
    }

    const double t_s = stream.TimeNow();
    // A live record grows: the status panel's and the timeline's span follow the clock's end.
    if (stream.live_edge()) {
      session.metadata.end_time_s = std::max(session.metadata.end_time_s, stream.playback().end_s);
    }
    if (Status s = stream.PublishCamera(ToCameraPose(camera)); !s.ok()) error = s.message();
    walk.Record(camera.position(), t_s);
    if (now - last_dose > std::chrono::duration<double>(kDoseEvery) && walk.version() != dose_version &&
        walk.waypoints().size() >= 2 && !queries.dose_pending()) {
      queries.AskDose(walk.Request(m.name));
      dose_version = walk.version();
      last_dose = now;
    }
    auto bound = drawer.Update(stream, t_s);
    if (!bound.ok()) return bound.status();
    if (!stream.last_error().empty()) error = stream.last_error();

    int width = 0, height = 0, window_w = 0, window_h = 0;
    glfwGetFramebufferSize(window, &width, &height);
    glfwGetWindowSize(window, &window_w, &window_h);
    if (width > 0 && height > 0 && window_w > 0 && window_h > 0) {
      const float aspect = static_cast<float>(width) / static_cast<float>(height);
      if (input.click) {
        // Window coordinates to framebuffer pixels (they differ on high-density screens).
        const double sx = static_cast<double>(width) / window_w, sy = static_cast<double>(height) / window_h;
        std::optional<SectionPlane> plane;
        if (shown.section) plane = SectionPlane{shown.section->axis, shown.section->position_m};
        queries.AskVisibility(ClickRequest(m.name, t_s, camera, width, height, input.click->x * sx, input.click->y * sy),
                              ClickProbe{ClickProbeFields(shown.uncertainty.on), plane});
        input.click.reset();
      }
      if (input.toggle_recording || clicked.toggle_recording) TS_RETURN_IF_ERROR(capture.ToggleRecording(width, height));
      input.toggle_recording = false;
      TS_RETURN_IF_ERROR(capture.Capture(width, height, input.screenshot || clicked.screenshot,
                                         [&] { return drawer.Draw(camera, aspect, t_s); }));
      input.screenshot = false;

      (*renderer)->BindWindow(width, height);
      TS_RETURN_IF_ERROR(drawer.Draw(camera, aspect, t_s));
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      HudView view;
      view.metadata = &m;
      view.playback = stream.playback();
      view.time_s = t_s;
      view.frame_ms = frame_ms;
      view.view_label = render::ViewLabel((*scene)->options());
      view.camera_m = camera.position();
      view.has_keyframes = *bound;
      view.error = error;
      view.visibility = queries.visibility();
      // A click that probed a point: its history, when the history panel is open.
      if (view.visibility && view.visibility->serial > history_click && view.visibility->probe) {
        history_click = view.visibility->serial;
        if (history_panel.open()) history_panel.AskAt(view.visibility->probe_point_m);
      }
      view.dose = queries.dose();
      view.walk_waypoints = walk.waypoints().size();
      view.capture_note = capture.note();
      view.recording = capture.recording();
      view.show_keys = show_keys;
      view.view_projection = camera.Projection(aspect) * camera.View();
      view.width = window_w;
      view.height = window_h;
      view.section = shown.section;
      view.colour_bar = (*scene)->colour_bar();
      view.uncertainty = shown.uncertainty;
      if (drawer.section()) view.hatch_legend = HatchLegend(*drawer.section());
      if (stream.session()) {
        view.session_note = "session " + stream.session()->name +
                            (follower ? ": following its clock (its lead drives the timeline)" : ": leading");
      }
      view.timeline_locked = follower;
      view.lost_note = stream.lost_note();
      view.live = MarkLiveEdge(stream.live_edge(), view.playback.live, t_s, stream.ServerNow());
      view.option_error = session.checked.error;
      view.ui_scale = ui_scale;
      const PanelsDrawn drawn = DrawPanels(view, effects, sensor_panel, book.viewpoints(), book.tour_keys(), book.note());
      hud_actions = drawn.hud;
      panel_actions = drawn.viewpoints;
      if (drawn.effects_changed) {
        (*scene)->set_options(effects.options);
        (*scene)->set_particles_enabled(effects.particles);
      }
      if (drawn.sensor_marks_changed) TS_RETURN_IF_ERROR(mark_sensors());
      const AnalysisBoxes analysis_boxes =
          PlaceAnalysisPanels(LayoutPanels(static_cast<float>(window_w), static_cast<float>(window_h), ui_scale),
                              front_panel.open(), history_panel.open(), ui_scale);
      xt_actions = front_panel.Draw(analysis_boxes.front, t_s, camera.position().x);
      history_panel.Draw(analysis_boxes.history, t_s);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    glfwSwapBuffers(window);
  }
  return capture.StopRecording();
}

}  // namespace ts::viewer
