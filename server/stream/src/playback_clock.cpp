#include "ts/stream/playback_clock.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ts/proto/playback_time.h"

namespace ts::stream {
namespace {

// Keyframe times within this of the clock count as "at" it (times are seconds of a record).
constexpr double kAtKeyframeS = 1e-9;

}  // namespace

PlaybackClock::PlaybackClock(double start_s, double end_s, double time_s, double now) {
  state_.start_s = start_s;
  state_.end_s = end_s;
  state_.time_s = std::clamp(time_s, start_s, end_s);
  state_.server_time_s = now;
  state_.version = 1;
}

void PlaybackClock::Rebase(double now) {
  state_.time_s = state_.TimeAt(now);
  state_.server_time_s = now;
}

void PlaybackClock::LeaveLive(double now) {
  if (!state_.live) return;
  state_.live = false;
  state_.playing = false;
  state_.time_s = state_.end_s;
  state_.server_time_s = now;
}

void PlaybackClock::GoLive(bool record_live, double now) {
  Settle(now);
  Rebase(now);
  state_.playing = false;
  state_.time_s = state_.end_s;
  state_.live = record_live;
  ++state_.version;
}

void PlaybackClock::Extend(double start_s, double end_s, bool record_live, double now) {
  Settle(now);
  Rebase(now);
  state_.start_s = start_s;
  state_.end_s = std::max(start_s, end_s);
  // Riding the edge of a record that closes: at its last time, paused there.
  state_.time_s = state_.live ? state_.end_s : std::clamp(state_.time_s, state_.start_s, state_.end_s);
  if (!record_live) state_.live = false;
  ++state_.version;
}

bool PlaybackClock::Settle(double now) {
  if (!state_.playing || state_.loop) return false;
  const double raw = state_.time_s + state_.speed * (now - state_.server_time_s);
  const bool ended = state_.speed > 0 ? raw >= state_.end_s : raw <= state_.start_s;
  if (!ended) return false;
  state_.time_s = state_.speed > 0 ? state_.end_s : state_.start_s;
  state_.server_time_s = now;
  state_.playing = false;
  ++state_.version;
  return true;
}

void PlaybackClock::Play(bool play, double now) {
  if (play && state_.live) return;  // riding the edge is playing already
  LeaveLive(now);
  Settle(now);
  Rebase(now);
  if (play && !state_.loop) {
    if (state_.speed > 0 && state_.time_s >= state_.end_s) state_.time_s = state_.start_s;
    if (state_.speed < 0 && state_.time_s <= state_.start_s) state_.time_s = state_.end_s;
  }
  state_.playing = play;
  ++state_.version;
}

Result<bool> PlaybackClock::SetSpeed(double speed, double now) {
  const double magnitude = std::fabs(speed);
  if (!std::isfinite(speed) || magnitude < kMinSpeed * (1 - 1e-12) || magnitude > kMaxSpeed * (1 + 1e-12)) {
    return Status::InvalidArgument(
        "speed must be between 0.1 and 16 in magnitude (negative rewinds), not " + std::to_string(speed), "speed");
  }
  LeaveLive(now);
  Settle(now);
  Rebase(now);
  state_.speed = speed;
  ++state_.version;
  return true;
}

Result<bool> PlaybackClock::Seek(double time_s, double now) {
  if (!std::isfinite(time_s)) return Status::InvalidArgument("seek_s must be a finite time", "seek_s");
  LeaveLive(now);
  Settle(now);
  state_.time_s = std::clamp(time_s, state_.start_s, state_.end_s);
  state_.server_time_s = now;
  ++state_.version;
  return true;
}

void PlaybackClock::Step(int n, std::span<const double> times, double now) {
  LeaveLive(now);
  Settle(now);
  Rebase(now);
  state_.playing = false;
  ++state_.version;
  if (times.empty() || n == 0) return;
  const double t = state_.time_s;
  const auto count = static_cast<long>(times.size());
  // The first keyframe not before t (minus the tolerance): "at" it when it is within the tolerance.
  const long at = std::lower_bound(times.begin(), times.end(), t - kAtKeyframeS) - times.begin();
  long target = 0;
  if (at < count && std::fabs(times[static_cast<std::size_t>(at)] - t) <= kAtKeyframeS) {
    target = at + n;
  } else if (n > 0) {
    target = at + n - 1;  // `at` is the first one after t
  } else {
    target = at + n;  // at - 1 is the last one before t
  }
  target = std::clamp(target, 0L, count - 1);
  state_.time_s = std::clamp(times[static_cast<std::size_t>(target)], state_.start_s, state_.end_s);
}

void PlaybackClock::SetLoop(bool loop, double now) {
  LeaveLive(now);
  Settle(now);
  Rebase(now);
  state_.loop = loop;
  ++state_.version;
}

void PlaybackClock::RealTime(double now) {
  LeaveLive(now);
  Settle(now);
  Rebase(now);
  state_.speed = 1;
  if (!state_.loop && state_.time_s >= state_.end_s) state_.time_s = state_.start_s;
  state_.playing = true;
  ++state_.version;
}

}  // namespace ts::stream
