#include "offscreen.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#include "camera_control.h"
#include "capture.h"
#include "convert.h"
#include "gl_context.h"
#include "offscreen_panels.h"
#include "png_writer.h"
#include "queries.h"
#include "scene_drawer.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"
#include "xt_offscreen.h"

namespace ts::viewer {
namespace {

constexpr std::chrono::seconds kKeyframeTimeout{60};

Result<std::unique_ptr<GlContext>> OffscreenContext() {
  if (HasDisplay()) {
    auto hidden = CreateWindowContext(64, 64, "tunnelsight offscreen", /*visible=*/false);
    if (hidden.ok()) return hidden;
  }
  return CreateHeadlessContext();
}

// A context, a renderer, the scene and a target of the wanted size, destroyed in the right order.
class OffscreenFrames {
 public:
  static Result<std::unique_ptr<OffscreenFrames>> Create(const render::TunnelScene& description, int width,
                                                         int height) {
    std::unique_ptr<OffscreenFrames> f(new OffscreenFrames());
    auto context = OffscreenContext();
    if (!context.ok()) return context.status();
    f->context_ = std::move(*context);
    auto renderer = render::gl::CreateGlRenderer();
    if (!renderer.ok()) return renderer.status();
    f->renderer_ = std::move(*renderer);
    auto scene = render::Scene::Create(*f->renderer_, description);
    if (!scene.ok()) return scene.status();
    f->scene_ = std::move(*scene);
    auto target = f->renderer_->CreateTarget(width, height);
    if (!target.ok()) return target.status();
    f->target_ = std::move(*target);
    f->drawer_ = std::make_unique<SceneDrawer>(*f->scene_);
    f->aspect_ = static_cast<float>(width) / static_cast<float>(height);
    return f;
  }
  ~OffscreenFrames() {
    drawer_.reset();
    target_.reset();
    scene_.reset();
    renderer_.reset();
    context_.reset();
  }

  // Quality, markers and sensor marks as the command line asked (the sensors of `metadata`); pass
  // timing for --benchmark --passes.
  Status Configure(const ViewerOptions& options, const client::ExperimentMetadata& metadata) {
    scene_->set_options(RenderOptionsOf(options));
    scene_->set_measure_passes(options.benchmark && options.passes);
    if (!SensorMarksShown(options.sensor_marks, metadata.sensors.size())) return Status::Ok();
    return scene_->SetSensors(SensorPositions(metadata.sensors), -1);
  }
  const render::PassTimes& pass_times() const { return scene_->pass_times(); }
  const render::ColourBar* colour_bar() const { return scene_->colour_bar(); }

  // Shows `section` on every frame (none when nullopt). Ask the stream for its field first.
  void ShowSection(const std::optional<SectionOption>& section, const UncertaintyOption& uncertainty) {
    drawer_->WantSection(section ? std::optional(ToCrossSection(*section, uncertainty)) : std::nullopt);
  }

  // The frame at `t_s` from `camera`, `overlay` (if any) drawn over it before it is read.
  // REQUIRES: the pair around t_s has arrived (SeekAndWait).
  Result<render::Image> Render(SceneStream& stream, double t_s, const render::Camera& camera,
                               const std::function<void()>& overlay = {}) {
    auto bound = drawer_->Update(stream, t_s);
    if (!bound.ok()) return bound.status();
    renderer_->BindTarget(*target_);
    TS_RETURN_IF_ERROR(drawer_->Draw(camera, aspect_, t_s));
    if (overlay) overlay();
    const auto read_start = std::chrono::steady_clock::now();
    auto image = renderer_->ReadPixels(*target_);
    read_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read_start).count();
    return image;
  }
  // How long the last Render's read-back took (with --passes, the drawing had finished before it).
  double read_ms() const { return read_ms_; }

 private:
  OffscreenFrames() = default;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::Scene> scene_;
  std::unique_ptr<render::RenderTarget> target_;
  std::unique_ptr<SceneDrawer> drawer_;
  float aspect_ = 1;
  double read_ms_ = 0;
};

render::Camera PoseCamera(const TourPose& pose, const render::TunnelScene& scene) {
  render::Camera camera = render::Camera::LookingAt(pose.position, pose.look_at);
  camera.set_clip(NearClip(scene), FarClip(scene));
  return camera;
}

double Percentile(std::vector<double> sorted, double p) {
  if (sorted.empty()) return 0;
  const auto i = static_cast<std::size_t>(std::min<double>(sorted.size() - 1, std::ceil(p * sorted.size()) - 1));
  return sorted[i];
}

}  // namespace

Status RenderOffscreen(Session& session, const ViewerOptions& options, const std::filesystem::path& out,
                       std::ostream& report) {
  // In a session, the time its clock shows (a wall tile's picture joins its neighbours' when the
  // lead has paused it).
  // A lead given --time has moved the session's clock there (OpenSession), and shows that time.
  const bool own_time = !options.session || (options.lead && options.time_s);
  double t_s = own_time ? options.time_s.value_or(session.metadata.start_time_s) : session.stream->TimeNow();
  // The network first, so a server error is reported before any GL work.
  if (options.section) {
    TS_RETURN_IF_ERROR(session.stream->ShowFields(SectionFields(options.section, options.uncertainty)));
  }
  if (session.stream->playback().live) {
    // --live, or a session riding the edge: the newest data whose keyframes have come.
    auto edge = session.stream->WaitForLiveEdge(kKeyframeTimeout);
    if (!edge.ok()) return edge.status();
    t_s = *edge;
  } else {
    TS_RETURN_IF_ERROR(session.stream->SeekAndWait(t_s, kKeyframeTimeout));
  }
  auto frames = OffscreenFrames::Create(session.scene, options.width, options.height);
  if (!frames.ok()) return frames.status();
  (*frames)->ShowSection(options.section, options.uncertainty);
  TS_RETURN_IF_ERROR((*frames)->Configure(options, session.metadata));
  const render::Camera camera = SessionCamera(options, *session.stream, session.scene, options.width, options.height,
                                              InitialCamera(options, session.scene));
  // --panels: the window's panels over the frame, as they would be laid out at this size.
  std::unique_ptr<OffscreenPanels> panels;
  std::optional<SensorPanel> sensors;
  EffectsChoice effects{RenderOptionsOf(options), true, SensorMarksShown(options.sensor_marks, session.metadata.sensors.size())};
  std::function<void()> overlay;
  if (options.panels) {
    auto made = OffscreenPanels::Create(options.ui_scale);
    if (!made.ok()) return made.status();
    panels = std::move(*made);
    sensors.emplace(session.host, session.port, session.tls, session.metadata.name, session.metadata.sensors);
    overlay = [&] {
      HudView view;
      view.metadata = &session.metadata;
      view.playback = session.stream->playback();
      view.time_s = t_s;
      view.camera_m = camera.position();
      view.has_keyframes = true;
      view.view_projection = camera.Projection(static_cast<float>(options.width) / static_cast<float>(options.height)) *
                             camera.View();
      view.width = options.width;
      view.height = options.height;
      view.section = options.section;
      view.colour_bar = (*frames)->colour_bar();
      view.uncertainty = options.uncertainty;
      view.option_error = session.checked.error;
      view.live = MarkLiveEdge(session.stream->live_edge(), view.playback.live, t_s, session.stream->ServerNow());
      view.ui_scale = options.ui_scale;
      view.show_keys = options.keys;
      panels->Draw(view, effects, *sensors);
    };
  }
  auto image = (*frames)->Render(*session.stream, t_s, camera, overlay);
  if (!image.ok()) return image.status();
  TS_RETURN_IF_ERROR(AddOffscreenFront(session, options, t_s, camera.position().x, *image, report));
  TS_RETURN_IF_ERROR(WritePng(*image, out));
  if (!options.click) return Status::Ok();
  QueryWorker queries(session.host, session.port, session.tls);
  const client::VisibilityRequest request = ClickRequest(session.metadata.name, t_s, camera, options.width,
                                                         options.height, options.click->x, options.click->y);
  std::optional<SectionPlane> plane;
  if (options.section) plane = SectionPlane{options.section->axis, options.section->position_m};
  auto answer = queries.WaitForVisibility(
      queries.AskVisibility(request, ClickProbe{ClickProbeFields(options.uncertainty.on), plane}), kKeyframeTimeout);
  if (!answer) return Status::Unavailable("no visibility answer within " + std::to_string(kKeyframeTimeout.count()) + " s");
  if (!answer->status.ok()) return answer->status;
  const auto& r = answer->result;
  report << fmt::format(
      "click {:g},{:g}: from {:.6f},{:.6f},{:.6f} direction {:.6f},{:.6f},{:.6f} t={:.3f}: {:.3f} m ({}) end "
      "{:.6f},{:.6f},{:.6f}\n",
      options.click->x, options.click->y, request.from_m[0], request.from_m[1], request.from_m[2], request.direction[0],
      request.direction[1], request.direction[2], request.time_s, r.distance_m, r.reason, r.end_m[0], r.end_m[1],
      r.end_m[2]);
  if (!answer->probe_status.ok()) return answer->probe_status;
  if (!answer->probe) return Status::Ok();
  const auto& p = answer->probe_point_m;
  report << fmt::format("probe at {:.3f},{:.3f},{:.3f}:", p[0], p[1], p[2]);
  const std::vector<std::string> values = ProbeLines(*answer->probe, options.uncertainty.on);
  for (std::size_t i = 0; i < values.size(); ++i) report << (i == 0 ? " " : "; ") << values[i];
  report << "\n";
  if (!options.history_out) return Status::Ok();
  // The history needs the clicked point: its plot goes into the frame written above, written again.
  const Status history = AddOffscreenHistory(session, options, answer->probe_point_m, t_s, *image, report);
  TS_RETURN_IF_ERROR(WritePng(*image, out));
  return history;
}

Status RecordTour(Session& session, const ViewerOptions& options, const Tour& tour, const std::filesystem::path& out,
                  std::ostream& progress) {
  if (options.section) {
    TS_RETURN_IF_ERROR(session.stream->ShowFields(SectionFields(options.section, options.uncertainty)));
  }
  TS_RETURN_IF_ERROR(session.stream->SeekAndWait(tour.Frame(0).t_s, kKeyframeTimeout));
  auto frames = OffscreenFrames::Create(session.scene, options.width, options.height);
  if (!frames.ok()) return frames.status();
  (*frames)->ShowSection(options.section, options.uncertainty);
  TS_RETURN_IF_ERROR((*frames)->Configure(options, session.metadata));
  auto sink = OpenFrameSink(out, options.width, options.height, tour.fps);
  if (!sink.ok()) return sink.status();
  const bool terminal = isatty(STDERR_FILENO) != 0 && &progress == &std::cerr;
  const int n = tour.frame_count();
  const auto started = std::chrono::steady_clock::now();
  int last_tenth = -1;
  for (int i = 0; i < n; ++i) {
    const TourPose pose = tour.Frame(i);
    TS_RETURN_IF_ERROR(session.stream->SeekAndWait(pose.t_s, kKeyframeTimeout));
    auto image = (*frames)->Render(*session.stream, pose.t_s, PoseCamera(pose, session.scene));
    if (!image.ok()) return image.status();
    TS_RETURN_IF_ERROR((*sink)->Write(*image));
    const int tenth = (i + 1) * 10 / n;
    if (terminal || tenth != last_tenth) {
      last_tenth = tenth;
      progress << (terminal ? "\r" : "")
               << fmt::format("recording {}: frame {}/{} ({:3}%), t = {:.1f} s", out.string(), i + 1, n,
                              (i + 1) * 100 / n, pose.t_s)
               << (terminal ? "" : "\n") << std::flush;
    }
  }
  if (terminal) progress << "\n";
  TS_RETURN_IF_ERROR((*sink)->Finish());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  progress << out.string() << ": " << (*sink)->frames() << " frames, " << options.width << "x" << options.height
           << ", " << took << " s\n";
  return Status::Ok();
}

Status RunBenchmark(Session& session, const ViewerOptions& asked, std::ostream& out) {
  const Tour tour = BenchmarkTour(session.scene, session.metadata.start_time_s, session.metadata.end_time_s);
  // Every effect on: the distance markers, and without --section a temperature section along the
  // tunnel a quarter of its width off the axis (the seed's own view of the smoke layer).
  ViewerOptions options = asked;
  options.markers = true;
  if (!options.section) options.section = SectionOption{1, -0.25 * session.metadata.tunnel_size_m[1], "temperature"};
  if (options.section) {
    TS_RETURN_IF_ERROR(session.stream->ShowFields(SectionFields(options.section, options.uncertainty)));
  }
  TS_RETURN_IF_ERROR(session.stream->SeekAndWait(tour.Frame(0).t_s, kKeyframeTimeout));
  auto frames = OffscreenFrames::Create(session.scene, options.width, options.height);
  if (!frames.ok()) return frames.status();
  (*frames)->ShowSection(options.section, options.uncertainty);
  TS_RETURN_IF_ERROR((*frames)->Configure(options, session.metadata));
  std::vector<double> frame_ms;
  render::PassTimes passes;  // sums over the steady frames
  double read_ms = 0;
  const int n = tour.frame_count();
  for (int i = 0; i < n; ++i) {
    const TourPose pose = tour.Frame(i);
    TS_RETURN_IF_ERROR(session.stream->SeekAndWait(pose.t_s, kKeyframeTimeout));
    const auto start = std::chrono::steady_clock::now();
    auto image = (*frames)->Render(*session.stream, pose.t_s, PoseCamera(pose, session.scene));
    if (!image.ok()) return image.status();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (i >= 5) {
      const render::PassTimes& p = (*frames)->pass_times();
      passes.setup_ms += p.setup_ms, passes.opaque_ms += p.opaque_ms;
      passes.transparent_ms += p.transparent_ms, passes.composite_ms += p.composite_ms;
      read_ms += (*frames)->read_ms();
    }
  }
  // The first frames compile shaders and warm caches: the steady state is what the target is about.
  const std::size_t warm = std::min<std::size_t>(5, frame_ms.size() / 10);
  std::vector<double> steady(frame_ms.begin() + static_cast<std::ptrdiff_t>(warm), frame_ms.end());
  std::sort(steady.begin(), steady.end());
  const double mean = std::accumulate(steady.begin(), steady.end(), 0.0) / static_cast<double>(steady.size());
  out << fmt::format("benchmark: {} frames at {}x{} over t = {:.0f}..{:.0f} s (first {} left out)\n", steady.size(),
                     options.width, options.height, tour.keyframes.front().t_s, tour.keyframes.back().t_s, warm);
  if (options.passes && n > 5) {
    const double k = 1.0 / (n - 5);
    out << fmt::format("passes_ms setup={:.2f} opaque={:.2f} transparent={:.2f} composite={:.2f} read={:.2f}\n",
                       passes.setup_ms * k, passes.opaque_ms * k, passes.transparent_ms * k, passes.composite_ms * k,
                       read_ms * k);
  }
  out << fmt::format("frame_ms mean={:.2f} p50={:.2f} p99={:.2f} fps={:.1f}\n", mean, Percentile(steady, 0.5),
                     Percentile(steady, 0.99), 1000.0 / mean);
  return Status::Ok();
}

}  // namespace ts::viewer
