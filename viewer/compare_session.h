// The second experiment of the split view (--compare OTHER, issue 18): its metadata and scene
// description, its own scene on the server (a SceneStream of its own, never in a shared session:
// it follows A's time, compare_follow.h), and the clock and space that map A onto it.
// Not thread-safe (the stream is): the render thread uses it.
#pragma once

#include <memory>
#include <optional>

#include "compare_camera.h"
#include "compare_clock.h"
#include "options.h"
#include "scene_stream.h"
#include "session.h"
#include "ts/client/client.h"
#include "ts/render/camera.h"
#include "ts/render/tunnel_scene.h"
#include "ts/status.h"

namespace ts::viewer {

struct CompareSession {
  client::ExperimentMetadata metadata;  // B's
  render::TunnelScene scene;
  std::unique_ptr<SceneStream> stream;
  CompareClock clock;
  CompareSpace space;
  double follow_tolerance_s = 0.5;  // FollowTolerance of B's keyframes
};

// Reads options.compare.other's metadata through `a`'s client and opens its scene paused at the
// time A's `t_a_s` maps to. kNotFound for an unknown experiment (the server's message),
// kInvalidArgument when OTHER is A itself.
Result<CompareSession> OpenCompare(Session& a, const ViewerOptions& options, double t_a_s);

// A's cross-section as B shows it: the same field on the plane mapped into B's tunnel.
std::optional<SectionOption> SectionInB(const std::optional<SectionOption>& a, const CompareSpace& space);

// The camera B's half draws with for A's `a` (z up, A's field of view): MapPoseToB, clipped for
// B's tunnel.
render::Camera CameraInB(const render::Camera& a, const CompareSession& b);

// Brings B's server clock to where B's half is drawn for A at `t_a_s` playing as `a` says
// (FollowCommands), sending what is needed.
Status FollowA(CompareSession& b, const client::PlaybackState& a, double t_a_s);

}  // namespace ts::viewer
