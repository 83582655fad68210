#include "compare_follow.h"

#include <algorithm>
#include <cmath>

namespace ts::viewer {

std::vector<client::PlaybackCommand> FollowCommands(const FollowInput& in) {
  std::vector<client::PlaybackCommand> out;
  const bool play = in.a_playing && in.b_inside;
  const double raw = in.a_speed * in.time_scale;
  const double speed = std::copysign(std::clamp(std::abs(raw), kMinFollowSpeed, kMaxFollowSpeed), raw);
  if (play && std::abs(in.b.speed - speed) > 1e-9) out.push_back(client::PlaybackCommand::Speed(speed));
  if (play != in.b.playing) out.push_back(play ? client::PlaybackCommand::Play() : client::PlaybackCommand::Pause());
  if (std::abs(in.b_now_s - in.t_b_s) > in.tolerance_s) out.push_back(client::PlaybackCommand::Seek(in.t_b_s));
  return out;
}

double FollowTolerance(const std::vector<double>& keyframe_times_s) {
  if (keyframe_times_s.size() < 2) return 0.5;
  const double span = keyframe_times_s.back() - keyframe_times_s.front();
  return std::max(0.1, 0.5 * span / static_cast<double>(keyframe_times_s.size() - 1));
}

}  // namespace ts::viewer
