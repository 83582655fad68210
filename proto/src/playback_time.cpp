#include "ts/proto/playback_time.h"

#include <algorithm>
#include <cmath>

#include "ts/proto/vocabulary.h"

namespace ts::proto {

double PlaybackTimeAt(const PlaybackTerms& clock, double now_s) {
  if (!clock.playing) return clock.time_s;
  const double raw = clock.time_s + clock.speed * (now_s - clock.server_time_s);
  if (!clock.loop) return std::clamp(raw, clock.start_s, clock.end_s);
  const double span = clock.end_s - clock.start_s;
  if (!(span > 0)) return clock.start_s;
  double into = std::fmod(raw - clock.start_s, span);
  if (into < 0) into += span;
  return clock.start_s + into;
}

double PlaybackState::TimeAt(double now_s) const {
  if (live) return end_s;
  return PlaybackTimeAt({playing, speed, loop, time_s, server_time_s, start_s, end_s}, now_s);
}

std::size_t FirstKeyframeAfter(std::span<const double> times_s, double t_s) {
  return static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), t_s) - times_s.begin());
}

double MixBetween(double t0_s, double t1_s, double t_s) {
  if (t1_s <= t0_s) return 0.0;
  return std::clamp((t_s - t0_s) / (t1_s - t0_s), 0.0, 1.0);
}

std::optional<KeyframeBracket> BracketKeyframes(std::span<const double> times_s, double t_s) {
  if (times_s.empty()) return std::nullopt;
  const std::size_t after = FirstKeyframeAfter(times_s, t_s);
  if (after == 0) return KeyframeBracket{0, 0, 0.0};
  if (after == times_s.size()) return KeyframeBracket{after - 1, after - 1, 0.0};
  return KeyframeBracket{after - 1, after, MixBetween(times_s[after - 1], times_s[after], t_s)};
}

}  // namespace ts::proto
