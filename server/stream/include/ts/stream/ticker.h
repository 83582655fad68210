// A thread that runs callbacks at given times: the scenes' wake-ups (a keyframe entering the
// lookahead window while nothing else happens). One thread for all scenes; callbacks must be short
// and must not block (they book work elsewhere), and must not own what owns the ticker (the
// destructor joins the thread). Owning no asio objects, it can outlive the network's io_context.
//
// Thread-safety: At and Stop may be called from any thread, At also from a callback. Stop (and the
// destructor) ends the thread; callbacks not yet due are dropped, and later At calls are ignored.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <thread>

#include "ts/mutex.h"

namespace ts::stream {

class Ticker {
 public:
  using Clock = std::chrono::steady_clock;

  Ticker();
  ~Ticker();
  Ticker(const Ticker&) = delete;
  Ticker& operator=(const Ticker&) = delete;

  // Runs `fn` on the ticker's thread at `when` (at once when that has passed).
  void At(Clock::time_point when, std::function<void()> fn);
  // Ends the thread and waits for it (not from a callback). Idempotent.
  void Stop();

 private:
  void Run();

  ts::Mutex mu_;
  ts::CondVar wake_;
  std::multimap<Clock::time_point, std::function<void()>> due_ GUARDED_BY(mu_);
  bool stop_ GUARDED_BY(mu_) = false;
  std::thread thread_;
};

}  // namespace ts::stream
