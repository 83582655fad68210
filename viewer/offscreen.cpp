#include "offscreen.h"

#include "convert.h"
#include "gl_context.h"
#include "playback.h"
#include "png_writer.h"
#include "ts/render/gl/gl_renderer.h"
#include "ts/render/scene.h"

namespace ts::viewer {
namespace {

Result<std::unique_ptr<GlContext>> OffscreenContext() {
  if (HasDisplay()) {
    auto hidden = CreateWindowContext(64, 64, "tunnelsight offscreen", /*visible=*/false);
    if (hidden.ok()) return hidden;
  }
  return CreateHeadlessContext();
}

Result<render::TemperatureGrid> FetchKeyframe(Session& session, double time_s) {
  auto frame = session.client->GetFrame(KeyframeRequest(session.metadata, time_s));
  if (!frame.ok()) return frame.status();
  return ToTemperatureGrid(*frame);
}

}  // namespace

Status RenderOffscreen(Session& session, const ViewerOptions& options, const std::filesystem::path& out) {
  const auto& metadata = session.metadata;
  const double t_s = options.time_s.value_or(metadata.start_time_s);
  const auto& times = metadata.keyframe_times_s;
  std::optional<render::TemperatureGrid> before, after;
  float mix = 0;
  // The network first, so a server error is reported before any GL work.
  if (auto pair = Bracket(times, t_s)) {
    auto a = FetchKeyframe(session, times[pair->before]);
    if (!a.ok()) return a.status();
    before = std::move(*a);
    if (pair->after == pair->before) {
      after = before;
    } else {
      auto b = FetchKeyframe(session, times[pair->after]);
      if (!b.ok()) return b.status();
      after = std::move(*b);
    }
    mix = pair->mix;
  }

  auto context = OffscreenContext();
  if (!context.ok()) return context.status();
  auto renderer = render::gl::CreateGlRenderer();
  if (!renderer.ok()) return renderer.status();
  // Everything GL dies inside this scope, before `renderer` and `context`.
  Status written = [&]() -> Status {
    auto scene = render::Scene::Create(**renderer, session.scene);
    if (!scene.ok()) return scene.status();
    if (before) TS_RETURN_IF_ERROR((*scene)->SetKeyframes(*before, *after));
    auto target = (*renderer)->CreateTarget(options.width, options.height);
    if (!target.ok()) return target.status();
    (*renderer)->BindTarget(**target);
    const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    TS_RETURN_IF_ERROR((*scene)->Draw(InitialCamera(options, session.scene), aspect, mix, static_cast<float>(t_s)));
    auto image = (*renderer)->ReadPixels(**target);
    if (!image.ok()) return image.status();
    return WritePng(*image, out);
  }();
  return written;
}

}  // namespace ts::viewer
