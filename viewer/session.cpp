#include "session.h"

#include <algorithm>

#include "camera_control.h"
#include "convert.h"
#include "session_camera.h"
#include "ts/render/scene.h"

namespace ts::viewer {

Result<Session> OpenSession(const ViewerOptions& options) {
  auto address = client::ParseHostPort(options.server);
  if (!address.ok()) return address.status();
  Session session;
  session.host = address->first;
  session.port = address->second;
  session.tls = options.tls;
  client::ConnectOptions connect;
  connect.client_name = "tunnelsight-viewer";
  connect.tls = options.tls;
  auto connected = client::Client::Connect(session.host, session.port, connect);
  if (!connected.ok()) return connected.status();
  session.client = std::move(*connected);

  std::string name;
  if (options.experiment) {
    name = *options.experiment;
  } else {
    auto list = session.client->ListExperiments();
    if (!list.ok()) return list.status();
    if (list->empty()) return Status::NotFound("the server at " + options.server + " holds no experiments");
    name = list->front().name;
  }
  auto metadata = session.client->GetMetadata(name);
  if (!metadata.ok()) return metadata.status();
  session.metadata = std::move(*metadata);

  session.checked = CheckAgainstExperiment(options, session.metadata);
  const ViewerOptions& usable = session.checked.usable;
  session.scene = ToTunnelScene(session.metadata, static_cast<float>(session.metadata.ambient_temperature_c));
  std::optional<StreamSession> shared;
  if (options.session) {
    shared = StreamSession{*options.session, options.lead,
                           options.wall ? client::Follow::kClockAndCamera : client::Follow::kClock};
  }
  auto stream = SceneStream::Open(session.host, session.port, session.tls, session.metadata, options.encoding,
                                  usable.time_s.value_or(session.metadata.start_time_s), shared);
  if (!stream.ok()) return stream.status();
  session.stream = std::move(*stream);
  // A session's clock is its own (a fresh one starts at 0): the lead sets it to the asked time.
  if (usable.session && usable.time_s && session.stream->leading()) {
    TS_RETURN_IF_ERROR(session.stream->Control(client::PlaybackCommand::Seek(*usable.time_s)));
  }
  // --live (a lead's or a scene's own clock: options.h refuses a follower's): to the newest data now.
  if (usable.live && (!usable.session || session.stream->leading())) {
    TS_RETURN_IF_ERROR(session.stream->Control(client::PlaybackCommand::GoLive()));
  }
  return session;
}

std::optional<WallLayout> WallOf(const ViewerOptions& options, int width, int height) {
  if (!options.wall) return std::nullopt;
  return WallLayout{options.wall->x, options.wall->y, width, height, options.bezel_px};
}

render::Camera SessionCamera(const ViewerOptions& options, const SceneStream& stream, const render::TunnelScene& scene,
                             int width, int height, const render::Camera& own) {
  auto wall = WallOf(options, width, height);
  if (!wall) return own;
  auto state = stream.session_state();
  client::CameraPose pose = state && state->camera ? *state->camera : ToCameraPose(own);
  return WallTileCamera(pose, *wall, options.tile.x, options.tile.y, FarClip(scene));
}

render::Camera InitialCamera(const ViewerOptions& options, const render::TunnelScene& scene) {
  render::Camera camera = render::DefaultCamera(scene);
  if (!options.camera && !options.look_at) return camera;
  const glm::vec3 eye = options.camera.value_or(camera.position());
  // An eye without a target looks along the tunnel towards the fire, level.
  glm::vec3 target = eye + glm::vec3(scene.fire_base_centre_m.x >= eye.x ? 1.0f : -1.0f, 0.0f, 0.0f);
  if (options.look_at) target = *options.look_at;
  render::Camera chosen = render::Camera::LookingAt(eye, target);
  chosen.set_clip(NearClip(scene), FarClip(scene));
  return chosen;
}

}  // namespace ts::viewer
