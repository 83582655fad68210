// Playback time and the keyframes it needs (seed Algorithm 1): the viewer keeps the two keyframes
// around the playback time and the GPU interpolates between them every frame. The clock itself is
// the server's (SceneStream); these are the pure helpers around it. No I/O, no state.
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

// The speed one step faster (steps > 0) or slower (steps < 0) than `speed`, by doublings, within
// the server's range: |speed| from 0.1 to 16, negative rewinds. Slowing down through 0.1 does not
// cross to rewinding (that is the rewind button's job).
double StepSpeed(double speed, int steps);

}  // namespace ts::viewer
