// Playback time and the keyframes it needs (seed Algorithm 1): the viewer keeps the two keyframes
// around the playback time and the GPU interpolates between them every frame. Pure values, no
// I/O; not thread-safe (the render thread owns them).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace ts::viewer {

// The keyframes around a time: indices into the keyframe times, and where the time lies between
// them (0 at `before`, 1 at `after`).
struct KeyframePair {
  std::size_t before = 0;
  std::size_t after = 0;
  float mix = 0;
  friend bool operator==(const KeyframePair&, const KeyframePair&) = default;
};

// The pair around `t_s` in increasing `times_s`. Outside the record, the time is held at its
// first or last keyframe (before == after). nullopt when there are no keyframes.
std::optional<KeyframePair> Bracket(std::span<const double> times_s, double t_s);

// Where `t_s` lies between keyframe times `t0_s` and `t1_s`, clamped to [0, 1] (0 when equal).
float MixBetween(double t0_s, double t1_s, double t_s);

// The playback clock: real time (1 s = 1 s) times `speed`, from the experiment's start, stopping
// at its end.
class PlaybackClock {
 public:
  PlaybackClock(double start_s, double end_s);

  // Moves time on by `wall_s` seconds of wall-clock time when playing; pauses at the end.
  void Advance(double wall_s);
  void TogglePlaying();
  // Jumps to `t_s`, held within the record.
  void Seek(double t_s);
  // Playback speed, a factor on real time, held within [1/64, 64].
  void set_speed(double speed);

  double time_s() const { return time_s_; }
  double speed() const { return speed_; }
  bool playing() const { return playing_; }

 private:
  double start_s_, end_s_;
  double time_s_;
  double speed_ = 1.0;
  bool playing_ = true;
};

}  // namespace ts::viewer
