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
#include "capture.h"
#include "effects_panel.h"
#include "gl_context.h"
#include "hud.h"
#include "panels.h"
#include "playback.h"
#include "queries.h"
#include "readout_text.h"
#include "scene_drawer.h"
#include "sensor_panel.h"
#include "session_camera.h"
#include "tour_writer.h"
#include "viewpoint_panel.h"
#include "viewpoints.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"
#include "ts/render/tunnel_scene.h"
#include "walk.h"

namespace ts::viewer {
namespace {

constexpr float kWalkSpeed = 8.0f;     // m/s; Shift runs four times faster
constexpr float kTurnSpeed = 1.2f;     // rad/s
constexpr float kClimbSpeed = 3.0f;    // m/s
constexpr float kMouseLook = 0.003f;   // rad per pixel of drag
constexpr double kDoseEvery = 2.0;     // s of wall time between dose requests
constexpr double kRecordFps = 30;      // what a window recording is encoded at
constexpr const char* kDefaultRecording = "var/record.mp4";
constexpr const char* kScreenshotFolder = "var";

// Key presses and clicks that act once (held keys are polled each frame).
struct PendingInput {
  bool toggle_play = false, rewind = false, loop = false, real_time = false;
  int speed_steps = 0;  // doublings (+) and halvings (-)
  int step = 0;         // keyframes
  bool screenshot = false, toggle_recording = false, toggle_keys = false;
  bool toggle_markers = false;  // M: the distance markers
  bool toggle_sensor_marks = false;  // N: the sensors marked in the tunnel
  bool toggle_analysis = false;  // V: realistic or analysis view
  bool toggle_uncertainty = false;  // U: the uncertainty view
  std::optional<glm::dvec2> click;  // window coordinates
  bool looking = false;
  glm::dvec2 last_cursor{0.0};
  glm::dvec2 look_delta{0.0};
  ViewpointActions viewpoint;  // Ctrl+digit, digit, K, J
};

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
    case GLFW_KEY_F12: in.screenshot = true; break;
    case GLFW_KEY_R: in.toggle_recording = true; break;
    case GLFW_KEY_F1: in.toggle_keys = true; break;
    case GLFW_KEY_M: in.toggle_markers = true; break;
    case GLFW_KEY_N: in.toggle_sensor_marks = true; break;
    case GLFW_KEY_V: in.toggle_analysis = true; break;
    case GLFW_KEY_U: in.toggle_uncertainty = true; break;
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

// `scale`: the tunnel's LengthScale, so that a model tunnel is walked through at its scaled pace.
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

// The window's content scale (1 on an ordinary screen, 2 on a high-density one), the larger axis.
float ContentScale(GLFWwindow* window) {
  float x = 1, y = 1;
  glfwGetWindowContentScale(window, &x, &y);
  const float s = std::max(x, y);
  return s > 0 ? s : 1.0f;
}

class ImGuiGuard {
 public:
  // `ui_scale`: the content scale; the font is rasterised at that size (sharp, not stretched) and
  // the style's paddings and sizes are scaled with it.
  ImGuiGuard(GLFWwindow* window, float ui_scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the viewer runs
    ImGui::StyleColorsDark();
    if (ui_scale != 1.0f) {
      ImFontConfig font;
      font.SizePixels = 13.0f * ui_scale;
      ImGui::GetIO().Fonts->AddFontDefault(&font);
      ImGui::GetStyle().ScaleAllSizes(ui_scale);
    }
    ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains the viewer's own callbacks
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiGuard() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiGuard(const ImGuiGuard&) = delete;
  ImGuiGuard& operator=(const ImGuiGuard&) = delete;
};

// The playback commands of this frame's keys, in the order they apply.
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
  in.toggle_play = in.rewind = in.loop = in.real_time = false;
  in.speed_steps = in.step = 0;
  return commands;
}

// Screenshots and recordings: the scene drawn a second time into a target of the window's size
// and read back (ts_render reads targets, not the window), without the HUD.
class WindowCapture {
 public:
  WindowCapture(render::Renderer& renderer, std::filesystem::path recording)
      : renderer_(renderer), recording_path_(std::move(recording)) {}

  bool recording() const { return sink_ != nullptr; }
  const std::string& note() const { return note_; }

  Status ToggleRecording(int width, int height) {
    if (sink_) return StopRecording();
    auto sink = OpenFrameSink(recording_path_, width, height, kRecordFps);
    if (!sink.ok()) {
      note_ = sink.status().message();
      return Status::Ok();
    }
    sink_ = std::move(*sink);
    note_ = "recording to " + recording_path_.string();
    return Status::Ok();
  }

  // Draws with `draw` into the capture target and takes the frame where it is wanted.
  template <typename DrawFn>
  Status Capture(int width, int height, bool screenshot, DrawFn&& draw) {
    if (!screenshot && !sink_) return Status::Ok();
    if (sink_ && (width != record_width_ || height != record_height_) && record_width_ != 0) {
      note_ = "the window changed size: recording stopped";
      return StopRecording();
    }
    if (!target_ || target_->width() != width || target_->height() != height) {
      auto target = renderer_.CreateTarget(width, height);
      if (!target.ok()) return target.status();
      target_ = std::move(*target);
    }
    renderer_.BindTarget(*target_);
    TS_RETURN_IF_ERROR(draw());
    auto image = renderer_.ReadPixels(*target_);
    if (!image.ok()) return image.status();
    if (screenshot) {
      auto path = WriteScreenshot(*image, kScreenshotFolder);
      note_ = path.ok() ? "screenshot " + path->string() : path.status().message();
    }
    if (sink_) {
      record_width_ = width, record_height_ = height;
      if (Status s = sink_->Write(*image); !s.ok()) {
        note_ = s.message();
        sink_.reset();
      }
    }
    return Status::Ok();
  }

  Status StopRecording() {
    if (!sink_) return Status::Ok();
    Status finished = sink_->Finish();
    note_ = finished.ok() ? recording_path_.string() + ": " + std::to_string(sink_->frames()) + " frames"
                          : finished.message();
    sink_.reset();
    record_width_ = record_height_ = 0;
    return Status::Ok();
  }

 private:
  render::Renderer& renderer_;
  std::filesystem::path recording_path_;
  std::unique_ptr<render::RenderTarget> target_;
  std::unique_ptr<FrameSink> sink_;
  int record_width_ = 0, record_height_ = 0;
  std::string note_;
};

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

// Saved viewpoints and the tour being flown: what the keys and the panel ask, done on the camera
// (and, for a recall, the clock) and written to their files.
class ViewpointBook {
 public:
  ViewpointBook(const ViewerOptions& options, const std::string& experiment)
      : path_(options.viewpoints ? std::filesystem::path(*options.viewpoints) : DefaultViewpointsFile(experiment)),
        tour_path_(std::filesystem::path(kScreenshotFolder) / ("tour-" + experiment + ".json")) {
    auto read = ReadViewpoints(path_, experiment);
    if (read.ok()) {
      viewpoints_ = std::move(*read);
    } else {
      viewpoints_.experiment = experiment;
      note_ = read.status().message();
    }
  }
  const Viewpoints& viewpoints() const { return viewpoints_; }
  std::size_t tour_keys() const { return tour_.size(); }
  const std::string& note() const { return note_; }

  // Applies `a`; a recall moves `camera` and returns the time to seek to.
  std::optional<double> Apply(const ViewpointActions& a, render::Camera& camera, double t_s, float near_m, float far_m) {
    const glm::vec3 look_at = camera.position() + kLookAtDistance * camera.Forward();
    std::optional<double> seek;
    if (a.save_slot) {
      viewpoints_.slots[static_cast<std::size_t>(*a.save_slot) - 1] = Viewpoint{camera.position(), look_at, t_s};
      Status saved = WriteViewpoints(viewpoints_, path_);
      note_ = saved.ok() ? "viewpoint " + std::to_string(*a.save_slot) + " saved to " + path_.string() : saved.message();
    }
    if (a.recall_slot) {
      if (const auto& v = viewpoints_.slots[static_cast<std::size_t>(*a.recall_slot) - 1]) {
        camera = render::Camera::LookingAt(v->position, v->look_at);
        camera.set_clip(near_m, far_m);
        seek = v->t_s;
        note_ = "viewpoint " + std::to_string(*a.recall_slot);
      } else {
        note_ = "viewpoint " + std::to_string(*a.recall_slot) + " is empty (Ctrl+" +
                std::to_string(*a.recall_slot) + " saves it)";
      }
    }
    if (a.add_tour_key) {
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
      tour_.Add(wall_s, t_s, camera.position(), look_at);
      note_ = "tour keyframe " + std::to_string(tour_.size());
    }
    if (a.write_tour) {
      Status written = WriteTour(tour_.tour(), tour_path_);
      note_ = written.ok() ? "tour of " + std::to_string(tour_.size()) + " keyframes written to " + tour_path_.string()
                           : written.message();
    }
    return seek;
  }

 private:
  std::filesystem::path path_, tour_path_;
  Viewpoints viewpoints_;
  TourRecorder tour_;
  std::string note_;
};

}  // namespace

Status RunWindow(Session& session, const ViewerOptions& options) {
  const auto& m = session.metadata;
  auto context = CreateWindowContext(options.width, options.height,
                                     "tunnelsight - " + (m.title.empty() ? m.name : m.title), /*visible=*/true);
  if (!context.ok()) return context.status();
  GLFWwindow* window = (*context)->window();
  glfwSwapInterval(1);
  PendingInput input;
  glfwSetWindowUserPointer(window, &input);
  glfwSetKeyCallback(window, OnKey);
  glfwSetMouseButtonCallback(window, OnMouseButton);
  glfwSetCursorPosCallback(window, OnCursor);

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
  WalkRecorder walk(session.scene.tunnel_size_m);
  SceneStream& stream = *session.stream;
  // A follower's clock is the session's: its lead plays it.
  if (!stream.session() || stream.leading()) TS_RETURN_IF_ERROR(stream.Control(client::PlaybackCommand::Play()));
  ShownSection shown;
  shown.uncertainty = options.uncertainty;
  if (options.section) TS_RETURN_IF_ERROR(ShowSection(stream, drawer, options.section, options.uncertainty, shown));

  render::Camera camera = InitialCamera(options, session.scene);
  const float far_m = FarClip(session.scene), near_m = NearClip(session.scene);
  ViewpointBook book(options, m.name);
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
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    glfwSwapBuffers(window);
  }
  return capture.StopRecording();
}

}  // namespace ts::viewer
