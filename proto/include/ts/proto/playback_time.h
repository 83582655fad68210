// The experiment time a PlaybackState (tunnelsight.proto) shows at a server time: the protocol's
// one definition, used by the server's playback clock and by every client that follows a clock, so
// that both sides agree to the last bit.
//   playing ? clamp_or_loop(time_s + speed * (now - server_time_s)) : time_s
// And the keyframes around such a time: the pair the server's scheduler sends first for a playhead
// and the pair a viewer blends between (seed Algorithm 1), from one search.
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace ts::proto {

struct PlaybackTerms {
  bool playing = false;
  double speed = 1;
  bool loop = false;
  double time_s = 0, server_time_s = 0, start_s = 0, end_s = 0;
};

// Clamped to [start_s, end_s] without loop; wrapped into [start_s, end_s) with it (start_s when the
// record has no length).
double PlaybackTimeAt(const PlaybackTerms& clock, double now_s);

// The index of the first of the increasing `times_s` after `t_s` (times_s.size() when none).
std::size_t FirstKeyframeAfter(std::span<const double> times_s, double t_s);

// Where `t_s` lies between keyframe times `t0_s` and `t1_s`, clamped to [0, 1] (0 when equal).
double MixBetween(double t0_s, double t1_s, double t_s);

// The keyframes around a time: indices into the keyframe times, and where the time lies between
// them (0 at `before`, 1 at `after`).
struct KeyframeBracket {
  std::size_t before = 0, after = 0;
  double mix = 0;
};

// The last keyframe at or before `t_s` and the first after it. Outside the record the time is held
// at its first or last keyframe (before == after, mix 0). None when there are no keyframes.
std::optional<KeyframeBracket> BracketKeyframes(std::span<const double> times_s, double t_s);

}  // namespace ts::proto
