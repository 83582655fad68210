#include "ts/proto/vocabulary_wire.h"

namespace ts::proto {

v1::Encoding ToProto(Encoding encoding) {
  switch (encoding) {
    case Encoding::kFloat32:
      return v1::ENCODING_FLOAT32;
    case Encoding::kQuant16:
      return v1::ENCODING_QUANT16;
    case Encoding::kQuant8:
      return v1::ENCODING_QUANT8;
  }
  return v1::ENCODING_FLOAT32;
}

std::optional<Encoding> FromProto(v1::Encoding encoding) {
  switch (encoding) {
    case v1::ENCODING_FLOAT32:
      return Encoding::kFloat32;
    case v1::ENCODING_QUANT16:
      return Encoding::kQuant16;
    case v1::ENCODING_QUANT8:
      return Encoding::kQuant8;
    default:
      return std::nullopt;
  }
}

v1::Follow ToProto(Follow follow) {
  switch (follow) {
    case Follow::kClockAndCamera:
      return v1::FOLLOW_CLOCK_AND_CAMERA;
    case Follow::kClock:
      return v1::FOLLOW_CLOCK;
    case Follow::kDetached:
      return v1::DETACHED;
  }
  return v1::FOLLOW_CLOCK_AND_CAMERA;
}

std::optional<Follow> FromProto(v1::Follow follow) {
  switch (follow) {
    case v1::FOLLOW_UNSPECIFIED:
    case v1::FOLLOW_CLOCK_AND_CAMERA:
      return Follow::kClockAndCamera;
    case v1::FOLLOW_CLOCK:
      return Follow::kClock;
    case v1::DETACHED:
      return Follow::kDetached;
    default:
      return std::nullopt;
  }
}

v1::Vec3 ToProto(const std::array<double, 3>& v) {
  v1::Vec3 out;
  out.set_x(v[0]);
  out.set_y(v[1]);
  out.set_z(v[2]);
  return out;
}

std::array<double, 3> FromProto(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

v1::CameraPose ToProto(const CameraPose& c) {
  v1::CameraPose out;
  *out.mutable_eye_m() = ToProto(c.eye_m);
  *out.mutable_look_at_m() = ToProto(c.look_at_m);
  *out.mutable_up() = ToProto(c.up);
  out.set_fov_y_deg(c.fov_y_deg);
  return out;
}

CameraPose FromProto(const v1::CameraPose& c) {
  return {FromProto(c.eye_m()), FromProto(c.look_at_m()), FromProto(c.up()), c.fov_y_deg()};
}

v1::PlaybackState ToProto(const PlaybackState& s) {
  v1::PlaybackState out;
  out.set_playing(s.playing);
  out.set_speed(s.speed);
  out.set_loop(s.loop);
  out.set_time_s(s.time_s);
  out.set_server_time_s(s.server_time_s);
  out.set_start_s(s.start_s);
  out.set_end_s(s.end_s);
  out.set_version(s.version);
  out.set_live(s.live);
  return out;
}

PlaybackState FromProto(const v1::PlaybackState& p) {
  return {p.playing(), p.speed(), p.loop(),    p.time_s(), p.server_time_s(),
          p.start_s(), p.end_s(), p.version(), p.live()};
}

}  // namespace ts::proto
