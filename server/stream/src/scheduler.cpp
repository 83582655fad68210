#include "ts/stream/scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ts/proto/playback_time.h"

namespace ts::stream {
namespace {

// The wanted keyframes in order, each once (a window that wraps may reach one twice); a mark per
// keyframe, since a long window at speed holds hundreds and this runs for every keyframe sent.
class Wanted {
 public:
  explicit Wanted(std::size_t n) : seen_(n, false) {}
  void Add(long i) {
    const auto u = static_cast<std::uint32_t>(i);
    if (seen_[u]) return;
    seen_[u] = true;
    out_.push_back(u);
  }
  std::size_t size() const { return out_.size(); }
  std::vector<std::uint32_t> Take() { return std::move(out_); }

 private:
  std::vector<bool> seen_;
  std::vector<std::uint32_t> out_;
};

}  // namespace

void KeyframeSet::Reset(std::size_t n) {
  marks_.assign(n, 0);
  members_.clear();
}

void KeyframeSet::Regrow(std::size_t n, std::uint32_t keep_below) {
  std::erase_if(members_, [&](std::uint32_t i) {
    if (i < keep_below && i < n) return false;
    marks_[i] = 0;
    return true;
  });
  marks_.resize(n, 0);
}

void KeyframeSet::Insert(std::uint32_t i) {
  if (i >= marks_.size() || (marks_[i] & kMember)) return;
  marks_[i] |= kMember;
  members_.push_back(i);
}

void KeyframeSet::Clear() {
  for (std::uint32_t i : members_) marks_[i] = 0;
  members_.clear();
}

void KeyframeSet::RetainOnly(std::span<const std::uint32_t> keep) {
  for (std::uint32_t k : keep) {
    if (k < marks_.size()) marks_[k] |= kKeep;
  }
  std::erase_if(members_, [&](std::uint32_t i) {
    if (marks_[i] & kKeep) return false;
    marks_[i] = 0;
    return true;
  });
  for (std::uint32_t k : keep) {
    if (k < marks_.size()) marks_[k] &= static_cast<std::uint8_t>(~kKeep);
  }
}

std::vector<std::uint32_t> WantedKeyframes(std::span<const double> times, const PlaybackState& clock, double now,
                                           double lookahead_s) {
  if (times.empty()) return {};
  Wanted out(times.size());
  const long n = static_cast<long>(times.size());
  const double t = clock.TimeAt(now);
  const bool backwards = clock.playing && clock.speed < 0;
  // hi: the first keyframe after t; lo: the last at or before it.
  const auto hi = static_cast<long>(proto::FirstKeyframeAfter(times, t));
  const long lo = hi - 1;
  if (lo < 0) {
    out.Add(0);
  } else if (hi >= n) {
    out.Add(n - 1);
  } else if (backwards) {
    out.Add(hi);
    out.Add(lo);
  } else {
    out.Add(lo);
    out.Add(hi);
  }

  if (!clock.playing) {
    if (hi < n && hi + 1 < n) out.Add(hi + 1);
    if (lo - 1 >= 0) out.Add(lo - 1);
    return out.Take();
  }

  // Walk in the direction of play until a keyframe at or past the window's end, or wrap.
  const double reach = std::fabs(clock.speed) * std::max(0.0, lookahead_s);
  const double span = clock.end_s - clock.start_s;
  double remaining = reach;  // experiment seconds still to cover from `from`
  double from = t;
  long i = backwards ? lo : hi;
  for (std::size_t guard = 0; out.size() < kMaxWanted && guard < 2 * kMaxWanted; ++guard) {
    if (i < 0 || i >= n) {
      if (!clock.loop || !(span > 0)) break;
      // Around the end: the rest of the window continues from the other end.
      remaining -= backwards ? (from - clock.start_s) : (clock.end_s - from);
      if (remaining < 0) break;
      from = backwards ? clock.end_s : clock.start_s;
      i = backwards ? n - 1 : 0;
      continue;
    }
    const double k = times[static_cast<std::size_t>(i)];
    out.Add(i);
    const double travelled = backwards ? from - k : k - from;
    if (travelled >= remaining) break;  // this one is past the window's end: the far side of its last pair
    i += backwards ? -1 : 1;
  }
  return out.Take();
}

std::optional<double> NextChangeIn(std::span<const double> times, const PlaybackState& clock, double now,
                                   double lookahead_s, double max_wait_s) {
  if (!clock.playing) return std::nullopt;
  const double speed = std::fabs(clock.speed);
  if (!(speed > 0)) return std::nullopt;
  const bool backwards = clock.speed < 0;
  const double t = clock.TimeAt(now);
  const double window_end = t + clock.speed * std::max(0.0, lookahead_s);
  double wait = max_wait_s;
  // The next keyframe each of the playback and the window's end will cross, and the record's end.
  auto consider = [&](double at) {
    double distance = std::numeric_limits<double>::infinity();
    if (backwards) {
      auto it = std::lower_bound(times.begin(), times.end(), at);
      if (it != times.begin()) distance = at - *(it - 1);
      distance = std::min(distance, at - clock.start_s);
    } else {
      auto it = std::upper_bound(times.begin(), times.end(), at);
      if (it != times.end()) distance = *it - at;
      distance = std::min(distance, clock.end_s - at);
    }
    if (distance > 0 && std::isfinite(distance)) wait = std::min(wait, distance / speed);
  };
  consider(t);
  consider(window_end);
  // A little past the crossing, so that the re-evaluation sees the new side.
  return std::max(wait, 0.0) + 1e-3;
}

}  // namespace ts::stream
