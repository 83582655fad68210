#include "compare_session.h"

#include "camera_control.h"
#include "compare_follow.h"
#include "convert.h"
#include "session_camera.h"

namespace ts::viewer {

Result<CompareSession> OpenCompare(Session& a, const ViewerOptions& options, double t_a_s) {
  const std::string& other = *options.compare.other;
  if (other == a.metadata.name) {
    return Status::InvalidArgument("--compare " + other + ": that is the experiment shown (A); name another");
  }
  CompareSession b;
  auto metadata = a.client->GetMetadata(other);
  if (!metadata.ok()) return metadata.status();
  b.metadata = std::move(*metadata);
  b.scene = ToTunnelScene(b.metadata, static_cast<float>(b.metadata.ambient_temperature_c));
  b.clock = MakeCompareClock(a.metadata, b.metadata, options.compare);
  b.space = MakeCompareSpace(a.metadata, b.metadata, options.compare);
  b.follow_tolerance_s = FollowTolerance(b.metadata.keyframe_times_s);
  auto stream =
      SceneStream::Open(a.host, a.port, a.tls, b.metadata, options.encoding, b.clock.ShownTimeB(t_a_s), std::nullopt);
  if (!stream.ok()) return stream.status();
  b.stream = std::move(*stream);
  return b;
}

std::optional<SectionOption> SectionInB(const std::optional<SectionOption>& a, const CompareSpace& space) {
  if (!a) return std::nullopt;
  SectionOption b = *a;
  b.position_m = space.AxisToB(a->axis, a->position_m);
  return b;
}

render::Camera CameraInB(const render::Camera& a, const CompareSession& b) {
  render::Camera camera = FromCameraPose(MapPoseToB(ToCameraPose(a), b.space), FarClip(b.scene));
  camera.set_clip(NearClip(b.scene), FarClip(b.scene));
  return camera;
}

Status FollowA(CompareSession& b, const client::PlaybackState& a, double t_a_s) {
  FollowInput in;
  in.b = b.stream->playback();
  in.b_now_s = b.stream->TimeNow();
  in.a_playing = a.playing;
  in.a_speed = a.speed;
  in.t_b_s = b.clock.ShownTimeB(t_a_s);
  in.b_inside = b.clock.OutsideNote(t_a_s).empty();
  in.time_scale = b.clock.time_scale;
  in.tolerance_s = b.follow_tolerance_s;
  for (const auto& command : FollowCommands(in)) TS_RETURN_IF_ERROR(b.stream->Control(command));
  return Status::Ok();
}

}  // namespace ts::viewer
