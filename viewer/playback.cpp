#include "playback.h"

#include <algorithm>

namespace ts::viewer {

std::optional<KeyframePair> Bracket(std::span<const double> times_s, double t_s) {
  if (times_s.empty()) return std::nullopt;
  if (t_s <= times_s.front()) return KeyframePair{0, 0, 0.0f};
  const std::size_t last = times_s.size() - 1;
  if (t_s >= times_s.back()) return KeyframePair{last, last, 0.0f};
  // The first keyframe after t: t lies in [times[after-1], times[after]).
  const auto after = static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), t_s) - times_s.begin());
  const std::size_t before = after - 1;
  return KeyframePair{before, after, MixBetween(times_s[before], times_s[after], t_s)};
}

float MixBetween(double t0_s, double t1_s, double t_s) {
  if (t1_s <= t0_s) return 0.0f;
  return static_cast<float>(std::clamp((t_s - t0_s) / (t1_s - t0_s), 0.0, 1.0));
}

PlaybackClock::PlaybackClock(double start_s, double end_s)
    : start_s_(start_s), end_s_(std::max(start_s, end_s)), time_s_(start_s) {}

void PlaybackClock::Advance(double wall_s) {
  if (!playing_) return;
  time_s_ += wall_s * speed_;
  if (time_s_ >= end_s_) {
    time_s_ = end_s_;
    playing_ = false;
  }
}

void PlaybackClock::TogglePlaying() {
  // Playing again from the end starts over.
  if (!playing_ && time_s_ >= end_s_) time_s_ = start_s_;
  playing_ = !playing_;
}

void PlaybackClock::Seek(double t_s) { time_s_ = std::clamp(t_s, start_s_, end_s_); }

void PlaybackClock::set_speed(double speed) { speed_ = std::clamp(speed, 1.0 / 64.0, 64.0); }

}  // namespace ts::viewer
