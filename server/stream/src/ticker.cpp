#include "ts/stream/ticker.h"

namespace ts::stream {

Ticker::Ticker() : thread_([this] { Run(); }) {}

Ticker::~Ticker() { Stop(); }

void Ticker::Stop() {
  {
    ts::MutexLock lock(mu_);
    stop_ = true;
    due_.clear();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Ticker::At(Clock::time_point when, std::function<void()> fn) {
  bool earliest = false;
  {
    ts::MutexLock lock(mu_);
    if (stop_) return;
    const auto added = due_.emplace(when, std::move(fn));
    earliest = added == due_.begin();
  }
  // A later entry changes nothing the thread waits for: waking it would only cost a switch.
  if (earliest) wake_.notify_one();
}

void Ticker::Run() {
  ts::MutexLock lock(mu_);
  while (!stop_) {
    if (due_.empty()) {
      wake_.wait(lock);
      continue;
    }
    const auto first = due_.begin()->first;
    if (Clock::now() < first) {
      wake_.wait_until(lock, first);
      continue;
    }
    auto fn = std::move(due_.begin()->second);
    due_.erase(due_.begin());
    lock.unlock();
    try {
      fn();
    } catch (const std::exception&) {
      // A wake-up that fails leaves its scene to the next event; the ticker must go on for the others.
    }
    lock.lock();
  }
}

}  // namespace ts::stream
