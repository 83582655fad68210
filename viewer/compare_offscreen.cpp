#include "compare_offscreen.h"

#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <chrono>
#include <memory>

#include "camera_control.h"
#include "compare_hud.h"
#include "compare_plan.h"
#include "compare_sensor.h"
#include "convert.h"
#include "difference_request.h"
#include "difference_worker.h"
#include "gl_context.h"
#include "offscreen_panels.h"
#include "panels.h"
#include "png_writer.h"
#include "section_spec.h"
#include "ts/render/gl/gl_renderer.h"

namespace ts::viewer {
namespace {

constexpr std::chrono::seconds kAnswerTimeout{60};
constexpr int kSettleFrames = 6;  // as OffscreenPanels: auto-sized panels settle over a few frames

Result<std::unique_ptr<GlContext>> OffscreenContext() {
  if (HasDisplay()) {
    auto hidden = CreateWindowContext(64, 64, "tunnelsight compare offscreen", /*visible=*/false);
    if (hidden.ok()) return hidden;
  }
  return CreateHeadlessContext();
}

// `picked`: the sensor compared (-1: none), marked even when the marks are off.
Status Configure(render::Scene& scene, const ViewerOptions& options, const client::ExperimentMetadata& m, int picked) {
  scene.set_options(RenderOptionsOf(options));
  const std::vector<glm::vec3> positions = SensorPositions(m.sensors);
  if (SensorMarksShown(options.sensor_marks, m.sensors.size())) return scene.SetSensors(positions, picked);
  if (picked < 0) return Status::Ok();
  return scene.SetSensors(std::vector<glm::vec3>{positions[static_cast<std::size_t>(picked)]}, 0);
}

void ReportHalf(std::ostream& report, char which, const client::ExperimentMetadata& m, double t_s) {
  report << fmt::format("{} {}: t = {:.3f} s, {:.3f} s since ignition\n", which, m.name, t_s, t_s - m.ignition_s);
}

}  // namespace

double OffscreenTimeA(const Session& a, const ViewerOptions& options) {
  const bool own_time = !options.session || (options.lead && options.time_s);
  return own_time ? options.time_s.value_or(a.metadata.start_time_s) : a.stream->TimeNow();
}

Status RenderCompareOffscreen(Session& a, CompareSession& b, const ViewerOptions& options,
                              const std::filesystem::path& out, std::ostream& report) {
  const double t_a = OffscreenTimeA(a, options);
  const double t_b = b.clock.ShownTimeB(t_a);
  const std::optional<SectionOption> section_b = SectionInB(options.section, b.space);
  // The network first, so a server error is reported before any GL work.
  if (options.section) {
    TS_RETURN_IF_ERROR(a.stream->ShowFields(SectionFields(options.section, options.uncertainty)));
    TS_RETURN_IF_ERROR(b.stream->ShowFields(SectionFields(section_b, options.uncertainty)));
  }
  std::unique_ptr<DifferenceWorker> difference;
  std::uint64_t asked = 0;
  if (options.compare.difference && options.section) {
    difference = std::make_unique<DifferenceWorker>(a.host, a.port, a.tls);
    asked =
        difference->Ask(MakeDifferenceRequest(a.metadata.name, b.metadata.name, *options.section,
                                              b.clock.SinceIgnitionA(t_a), options.compare, a.metadata.tunnel_size_m));
  }
  std::unique_ptr<SensorComparison> sensor;
  const int picked = options.compare.sensor ? SensorIndex(a.metadata.sensors, *options.compare.sensor) : -1;
  if (options.compare.sensor) {
    if (picked < 0) {
      return Status::InvalidArgument("--compare-sensor " + *options.compare.sensor + ": " + a.metadata.name +
                                     " has no such sensor");
    }
    sensor =
        std::make_unique<SensorComparison>(a.host, a.port, a.tls, a.metadata.name, b.metadata.name, options.compare);
    sensor->Pick(*options.compare.sensor);
  }
  TS_RETURN_IF_ERROR(a.stream->SeekAndWait(t_a, kAnswerTimeout));
  TS_RETURN_IF_ERROR(b.stream->SeekAndWait(t_b, kAnswerTimeout));

  auto context = OffscreenContext();
  if (!context.ok()) return context.status();
  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  {
    auto frames = SplitFrames::Create(**renderer, a.scene, b.scene);
    if (!frames.ok()) return frames.status();
    SplitFrames& f = **frames;
    TS_RETURN_IF_ERROR(Configure(f.scene(Half::kA), options, a.metadata, picked));
    TS_RETURN_IF_ERROR(Configure(f.scene(Half::kB), options, b.metadata, -1));
    f.drawer(Half::kA).WantSection(
        options.section ? std::optional(ToCrossSection(*options.section, options.uncertainty)) : std::nullopt);
    f.drawer(Half::kB).WantSection(section_b ? std::optional(ToCrossSection(*section_b, options.uncertainty))
                                             : std::nullopt);
    const PicturePlan plan = PlanPicture(options, a, b, options.width, options.height, options.compare.split,
                                         InitialCamera(options, a.scene));
    TS_RETURN_IF_ERROR(f.Layout(options.width, options.height, plan.boxes, /*offscreen=*/true));
    if (plan.only != Half::kB) {
      auto drawn = f.Draw(Half::kA, *a.stream, t_a, plan.camera_a);
      if (!drawn.ok()) return drawn.status();
    }
    if (plan.only != Half::kA) {
      auto drawn = f.Draw(Half::kB, *b.stream, t_b, plan.camera_b);
      if (!drawn.ok()) return drawn.status();
    }
    TS_RETURN_IF_ERROR(f.Compose(plan.only));

    std::optional<DifferenceAnswer> answer;
    if (difference) {
      answer = difference->WaitFor(asked, kAnswerTimeout);
      if (!answer) answer = DifferenceAnswer{asked, {}, Status::Unavailable("no difference answer within 60 s"), {}};
    }
    if (sensor) (void)sensor->WaitFor(kAnswerTimeout);
    // A wall tile draws no GUI; every other split-view frame carries its labels (which half is
    // which, and when), with --panels the window's panels too.
    if (!options.wall) {
      auto gui = OffscreenPanels::Create(options.ui_scale);
      if (!gui.ok()) return gui.status();
      ImGuiIO& io = ImGui::GetIO();
      io.DisplaySize = ImVec2(static_cast<float>(options.width), static_cast<float>(options.height));
      io.DisplayFramebufferScale = ImVec2(1, 1);
      io.DeltaTime = 1.0f / 30.0f;
      EffectsChoice effects{RenderOptionsOf(options), true,
                            SensorMarksShown(options.sensor_marks, a.metadata.sensors.size())};
      SensorPanel sensors(a.host, a.port, a.tls, a.metadata.name, a.metadata.sensors);
      if (options.panels && picked >= 0) {
        sensors.Pick(picked);
        (void)sensors.WaitForSeries(kAnswerTimeout);
      }
      const Viewpoints none;
      const PanelLayout layout =
          LayoutPanels(static_cast<float>(options.width), static_cast<float>(options.height), options.ui_scale);
      CompareHudView hud;
      hud.a = &a.metadata;
      hud.b = &b.metadata;
      hud.clock = &b.clock;
      hud.compare = &options.compare;
      hud.t_a_s = t_a;
      hud.boxes = plan.boxes;
      hud.width = options.width;
      hud.height = options.height;
      hud.ui_scale = options.ui_scale;
      hud.difference_on = difference != nullptr;
      hud.section = options.section;
      hud.difference = answer;
      hud.difference_bottom = options.panels ? layout.timeline.y - layout.gap : static_cast<float>(options.height) - 8;
      if (options.panels) {
        hud.free_left = layout.status.x + layout.status.w + layout.gap;
        hud.free_right = layout.right.x - layout.gap;
      }
      for (int i = 0; i <= kSettleFrames; ++i) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        if (options.panels) {
          HudView view;
          view.metadata = &a.metadata;
          view.playback = a.stream->playback();
          view.time_s = t_a;
          view.camera_m = plan.camera_a.position();
          view.has_keyframes = true;
          view.view_projection = plan.camera_a.Projection(f.Aspect(Half::kA)) * plan.camera_a.View();
          view.width = options.width;
          view.height = options.height;
          view.section = options.section;
          view.colour_bar = f.scene(Half::kA).colour_bar();
          view.uncertainty = options.uncertainty;
          view.option_error = a.checked.error;
          view.ui_scale = options.ui_scale;
          view.show_keys = options.keys;
          DrawPanels(view, effects, sensors, none, 0, "");
        }
        DrawCompareHud(hud);
        if (sensor) {
          const float w = 420 * options.ui_scale;
          // Right, under the labels; left of the panels' right column where that is drawn.
          const float right = options.panels ? layout.right.x - layout.gap : static_cast<float>(options.width) - 8;
          ImGui::SetNextWindowPos(ImVec2(right - w, 0.16f * static_cast<float>(options.height)), ImGuiCond_Always);
          ImGui::SetNextWindowSize(ImVec2(w, 0), ImGuiCond_Always);
          sensor->Draw(b.clock.SinceIgnitionA(t_a), options.ui_scale);
        }
        ImGui::Render();
      }
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    auto image = (*renderer)->ReadPixels(*f.whole());
    if (!image.ok()) return image.status();
    TS_RETURN_IF_ERROR(WritePng(*image, out));
    ReportHalf(report, 'A', a.metadata, t_a);
    ReportHalf(report, 'B', b.metadata, t_b);
    if (sensor) {
      if (!sensor->status().ok()) {
        report << "sensor " << *options.compare.sensor << ": " << sensor->status().message() << "\n";
      } else if (sensor->comparison()) {
        report << ComparisonLine(*sensor->comparison()) << "\n";
      }
    }
    if (answer) {
      if (answer->status.ok()) {
        const auto& r = answer->result;
        report << fmt::format("difference {} on {} = {:g} m: max |A - B| {:.3g} {} (A at {:.3f} s, B at {:.3f} s)\n",
                              r.field, answer->request.axis, answer->request.position_m, r.max_abs_difference, r.unit,
                              r.time_a_s, r.time_b_s);
      } else {
        report << "difference: " << answer->status.message() << "\n";
      }
    }
  }
  return Status::Ok();
}

}  // namespace ts::viewer
