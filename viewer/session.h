// What every viewer mode starts from: a connection to the server, the chosen experiment's
// metadata, and the scene description built from it.
// Not thread-safe: the Client belongs to the thread that opened the session.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "options.h"
#include "ts/client/client.h"
#include "ts/render/camera.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

struct Session {
  std::string host;
  std::uint16_t port = 0;
  std::unique_ptr<client::Client> client;
  client::ExperimentMetadata metadata;
  render::TunnelScene scene;
};

// Connects to options.server, picks options.experiment (or the first the server lists), reads its
// metadata, and measures the ambient temperature from the first keyframe. kUnavailable when the
// server cannot be reached, kNotFound for an unknown experiment or an empty server.
Result<Session> OpenSession(const ViewerOptions& options);

// The camera of --camera / --look-at, each defaulting to the default view's (scene.h).
render::Camera InitialCamera(const ViewerOptions& options, const render::TunnelScene& scene);

}  // namespace ts::viewer
