#include "ts/stream/convert.h"

#include <cmath>

namespace ts::stream {
namespace {

v1::Vec3 Vec(const core::Vec3& v) {
  v1::Vec3 out;
  out.set_x(v.x);
  out.set_y(v.y);
  out.set_z(v.z);
  return out;
}

}  // namespace

v1::Grid ToProto(const core::GridSpec& grid) {
  v1::Grid out;
  *out.mutable_origin_m() = Vec(grid.origin);
  *out.mutable_spacing_m() = Vec(grid.spacing);
  out.set_nx(grid.nx);
  out.set_ny(grid.ny);
  out.set_nz(grid.nz);
  return out;
}

v1::SessionState ToProto(const SessionSnapshot& s) {
  v1::SessionState out;
  out.set_name(s.name);
  out.set_experiment(s.experiment);
  *out.mutable_playback() = ToProto(s.playback);
  if (s.camera) *out.mutable_camera() = ToProto(*s.camera);
  out.set_lead_member_id(s.lead_member_id);
  out.set_members(s.members);
  out.set_camera_version(s.camera_version);
  return out;
}

Result<Follow> FollowOf(v1::Follow follow) {
  if (auto known = proto::FromProto(follow)) return *known;
  return Status::InvalidArgument("unknown follow mode " + std::to_string(follow), "follow");
}

Result<CameraPose> CameraOf(const v1::CameraPose& c) {
  const CameraPose pose = proto::FromProto(c);
  for (const auto* v : {&pose.eye_m, &pose.look_at_m, &pose.up}) {
    for (double x : *v) {
      if (!std::isfinite(x)) return Status::InvalidArgument("a camera needs finite vectors", "camera");
    }
  }
  const std::array<double, 3> view{pose.look_at_m[0] - pose.eye_m[0], pose.look_at_m[1] - pose.eye_m[1],
                                   pose.look_at_m[2] - pose.eye_m[2]};
  const double view_len = std::sqrt(view[0] * view[0] + view[1] * view[1] + view[2] * view[2]);
  const double up_len = std::sqrt(pose.up[0] * pose.up[0] + pose.up[1] * pose.up[1] + pose.up[2] * pose.up[2]);
  if (!(view_len > 0)) return Status::InvalidArgument("the camera's look_at_m equals its eye_m", "camera");
  if (!(up_len > 0)) return Status::InvalidArgument("the camera's up is zero", "camera");
  const std::array<double, 3> cross{view[1] * pose.up[2] - view[2] * pose.up[1],
                                    view[2] * pose.up[0] - view[0] * pose.up[2],
                                    view[0] * pose.up[1] - view[1] * pose.up[0]};
  const double cross_len = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
  if (cross_len <= 1e-9 * view_len * up_len)
    return Status::InvalidArgument("the camera's up is parallel to its view", "camera");
  if (!(pose.fov_y_deg > 0 && pose.fov_y_deg < 180)) {
    return Status::InvalidArgument("the camera's fov_y_deg must be in (0, 180)", "camera");
  }
  return pose;
}

Result<PlaybackAction> ActionOf(const v1::PlaybackRequest& r) {
  using Kind = PlaybackAction::Kind;
  switch (r.action_case()) {
    case v1::PlaybackRequest::kPlay:
      return PlaybackAction{Kind::kPlay, r.play() ? 1.0 : 0.0};
    case v1::PlaybackRequest::kSpeed:
      return PlaybackAction{Kind::kSpeed, r.speed()};
    case v1::PlaybackRequest::kSeekS:
      return PlaybackAction{Kind::kSeek, r.seek_s()};
    case v1::PlaybackRequest::kStep:
      return PlaybackAction{Kind::kStep, static_cast<double>(r.step())};
    case v1::PlaybackRequest::kLoop:
      return PlaybackAction{Kind::kLoop, r.loop() ? 1.0 : 0.0};
    case v1::PlaybackRequest::kRealTime:
      return PlaybackAction{Kind::kRealTime, r.real_time() ? 1.0 : 0.0};
    case v1::PlaybackRequest::kGoLive:
      return PlaybackAction{Kind::kGoLive, r.go_live() ? 1.0 : 0.0};
    case v1::PlaybackRequest::ACTION_NOT_SET:
      break;
  }
  return Status::InvalidArgument(
      "the playback request carries no action (play, speed, seek_s, step, loop or real_time)", "action");
}

}  // namespace ts::stream
