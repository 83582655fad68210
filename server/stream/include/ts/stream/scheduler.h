// Which keyframes a client must hold, most urgent first: the scheduler of one scene.
//
//   1. the two keyframes around the playback time (the one at or before it first, or, playing
//      backwards, the one after it first); one alone before the first or after the last keyframe;
//   2. playing: every keyframe the playback reaches within `lookahead_s` of real time, in the
//      direction of play, up to and including the first one at or past the end of that window (the
//      far side of the last pair it needs), wrapping around the record when looping;
//      paused: the neighbour on each side of the pair (so a step is served at once).
//
// After a seek or a spec change the caller starts again from this list, so the new bracketing pair
// goes first. Pure functions on plain values, thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "ts/stream/playback_clock.h"

namespace ts::stream {

// A set of keyframe indexes below n (the keyframes a client holds): a mark per keyframe and the list
// of members, so that insert, lookup and RetainOnly cost no allocation once sized (this runs twice
// for every keyframe sent). A plain value; not thread-safe.
class KeyframeSet {
 public:
  // Empty, for indexes below n.
  void Reset(std::size_t n);
  bool Contains(std::uint32_t i) const { return i < marks_.size() && (marks_[i] & kMember) != 0; }
  // An index at or past the Reset size is ignored.
  void Insert(std::uint32_t i);
  void Clear();
  // For indexes below n from now on, keeping the members below `keep_below` (a record that grew,
  // its times from keep_below on replaced).
  void Regrow(std::size_t n, std::uint32_t keep_below);
  // Drops every member that is not in `keep`.
  void RetainOnly(std::span<const std::uint32_t> keep);
  std::size_t size() const { return members_.size(); }

 private:
  static constexpr std::uint8_t kMember = 1, kKeep = 2;
  std::vector<std::uint8_t> marks_;
  std::vector<std::uint32_t> members_;
};

// At most this many keyframes are asked for ahead of the playback (bounds a 16x, 30 s window).
inline constexpr std::size_t kMaxWanted = 64;

// Indexes into `times` (sorted ascending, distinct), most urgent first, no repeats.
std::vector<std::uint32_t> WantedKeyframes(std::span<const double> times, const PlaybackState& clock, double now,
                                           double lookahead_s);

// Real seconds from `now` until WantedKeyframes may change (the playback or the end of its window
// crosses a keyframe, or the clock reaches an end), at most `max_wait_s`; nullopt when paused.
std::optional<double> NextChangeIn(std::span<const double> times, const PlaybackState& clock, double now,
                                   double lookahead_s, double max_wait_s = 0.5);

}  // namespace ts::stream
