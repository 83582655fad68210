// What every viewer mode starts from: a connection to the server, the chosen experiment's
// metadata, the scene description built from it, and the viewer's scene on the server
// (SceneStream) opened paused at the chosen time.
// Not thread-safe: the Client belongs to the thread that opened the session (the stream is).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "experiment_checks.h"
#include "options.h"
#include "scene_stream.h"
#include "ts/client/client.h"
#include "ts/render/camera.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"
#include "wall_frustum.h"

namespace ts::viewer {

struct Session {
  std::string host;
  std::uint16_t port = 0;
  client::TlsOptions tls;  // how every connection of this viewer reaches the server
  std::unique_ptr<client::Client> client;
  client::ExperimentMetadata metadata;
  render::TunnelScene scene;
  std::unique_ptr<SceneStream> stream;
  // The command line against the experiment (experiment_checks.h): what was out of range, and
  // the options to go on with (the scene was opened with those).
  ExperimentCheck checked;
};

// Connects to options.server, picks options.experiment (or the first the server lists), reads its
// metadata and opens the scene at options.time_s (default: the record's start), paused; with
// options.session, the scene follows that shared session (a wall tile its camera too); a lead
// given --time moves the session's clock there; with options.live the clock rides the newest data
// (GoLive). A --time or --section out of the experiment's range is left out and said in
// `checked.error` (the caller decides whether that ends the run).
// kUnavailable when the server cannot be reached, kNotFound for an unknown experiment or an empty
// server.
Result<Session> OpenSession(const ViewerOptions& options);

// The camera of --camera / --look-at, each defaulting to the default view's (scene.h).
render::Camera InitialCamera(const ViewerOptions& options, const render::TunnelScene& scene);

// The wall this viewer is a tile of, each tile `width` x `height` pixels (nullopt: not a wall).
std::optional<WallLayout> WallOf(const ViewerOptions& options, int width, int height);

// What a viewer draws with: a wall tile the session's presenter camera through its tile's frustum
// (`own` until the lead has set one); anyone else `own`.
render::Camera SessionCamera(const ViewerOptions& options, const SceneStream& stream, const render::TunnelScene& scene,
                             int width, int height, const render::Camera& own);

}  // namespace ts::viewer
