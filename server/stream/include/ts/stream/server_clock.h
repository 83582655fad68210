// The server's monotonic clock in seconds: what PlaybackState.server_time_s and ClockSyncReply
// speak. Seconds since the clock was made (the server's start), from std::chrono::steady_clock, so
// it never jumps with the wall clock. Everything that needs "now" takes a ServerClock function, so
// tests drive time by hand instead of sleeping.
//
// Thread-safety: Now may be called from any thread.
#pragma once

#include <chrono>
#include <functional>

namespace ts::stream {

// Returns server seconds; must be monotonic and thread-safe.
using ServerClock = std::function<double()>;

class MonotonicClock {
 public:
  MonotonicClock() : start_(std::chrono::steady_clock::now()) {}
  double Now() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  // A ServerClock reading this clock (a copy: its start is this one's).
  ServerClock AsFunction() const {
    return [start = start_] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ts::stream
