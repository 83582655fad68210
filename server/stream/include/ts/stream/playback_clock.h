// A playback clock: the experiment time a scene (or a shared session) shows at each instant of the
// server's clock, with the semantics of tunnelsight.v1.PlaybackState (proto/README.md, "Playback"):
//
//   time(T) = playing ? clamp_or_loop(time_s + speed * (T - server_time_s)) : time_s
//
// Every action first re-bases the state at `now` (time_s = time(now), server_time_s = now), then
// changes it and increments version, so a client that knows the state and the server's clock
// computes the same time as the server. Rules:
//   - speed: |speed| in [0.1, 16] (else kInvalidArgument, field "speed"); negative plays backwards.
//   - at an end without loop the clock stops there (Settle makes that explicit: paused at the end);
//     with loop it jumps to the other end and goes on.
//   - play at the end it would run off (forward at end_s, backward at start_s, without loop) starts
//     again from the other end, like a media player.
//   - seek: any finite time (else "seek_s"), clamped to [start_s, end_s]; playing or paused as before.
//   - step n: n keyframes from the current time (from the keyframe at it, or from the gap it is in:
//     +1 is the next keyframe after it, -1 the one before), clamped to the first and last, and pauses.
//   - real time: speed 1 and play.
//   - go live: the time is the end, and moves with it (Extend); any other action leaves it there.
//
// Pure: no clock of its own, no I/O; a plain value used by one thread at a time.
#pragma once

#include <cstdint>
#include <span>

#include "ts/proto/vocabulary.h"
#include "ts/status.h"

namespace ts::stream {

inline constexpr double kMinSpeed = 0.1;
inline constexpr double kMaxSpeed = 16.0;

// The protocol's own (ts/proto/vocabulary.h); a clock's versions start at 1.
using PlaybackState = proto::PlaybackState;

class PlaybackClock {
 public:
  // Paused at `time_s` (clamped to [start_s, end_s]), speed 1, no loop, version 1.
  // REQUIRES: start_s <= end_s, all finite.
  PlaybackClock(double start_s, double end_s, double time_s, double now);
  explicit PlaybackClock(PlaybackState state) : state_(state) {}

  const PlaybackState& state() const { return state_; }
  double TimeAt(double now) const { return state_.TimeAt(now); }

  // When playing without loop and an end was reached by `now`: paused at that end (a new version).
  // Whether the state changed.
  bool Settle(double now);

  void Play(bool play, double now);
  Result<bool> SetSpeed(double speed, double now);
  Result<bool> Seek(double time_s, double now);
  // `keyframe_times_s` sorted ascending; with none, the clock only pauses.
  void Step(int n, std::span<const double> keyframe_times_s, double now);
  void SetLoop(bool loop, double now);
  void RealTime(double now);
  // Rides the live edge (PlaybackState.live: the time is end_s, and follows Extend); on a record
  // that is not live, seeks to the end and pauses. Every other action leaves the live edge where it
  // is (play while live stays live).
  void GoLive(bool record_live, double now);
  // The record's span grew (or shrank to a closed record's): the time stays where it is, clamped,
  // or stays the end when live; `record_live` false also ends riding the edge (paused at the end).
  void Extend(double start_s, double end_s, bool record_live, double now);

 private:
  void Rebase(double now);
  // Leaves the live edge, paused there; no version change of its own.
  void LeaveLive(double now);

  PlaybackState state_;
};

}  // namespace ts::stream
