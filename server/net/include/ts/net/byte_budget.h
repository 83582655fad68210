// A server-wide budget of bytes (e.g. bytes buffered for unfinished messages, bytes of replies
// queued for clients that do not read): sessions charge what they hold and release it when they
// let go of it, so that the sum over every connection never passes the limit. A charge that would
// pass it is refused and changes nothing; a forced charge (small, unavoidable bytes such as an
// error reply) always succeeds and may pass it.
//
// Thread-safety: every method may be called from any thread (lock-free).
#pragma once

#include <atomic>
#include <cstddef>
#include <string>

namespace ts::net {

class ByteBudget {
 public:
  // `flag` names the setting that sets `limit` ("--max-buffered-mib"), for refusals.
  ByteBudget(std::size_t limit, std::string flag) : limit_(limit), flag_(std::move(flag)) {}
  ByteBudget(const ByteBudget&) = delete;
  ByteBudget& operator=(const ByteBudget&) = delete;

  // Adds `bytes` when the total stays at most the limit; whether it did.
  bool TryCharge(std::size_t bytes) {
    std::size_t used = used_.load(std::memory_order_relaxed);
    do {
      if (bytes > limit_ || used > limit_ - bytes) return false;
    } while (!used_.compare_exchange_weak(used, used + bytes, std::memory_order_relaxed));
    return true;
  }
  void ForceCharge(std::size_t bytes) { used_.fetch_add(bytes, std::memory_order_relaxed); }
  // REQUIRES: `bytes` were charged and not yet released.
  void Release(std::size_t bytes) { used_.fetch_sub(bytes, std::memory_order_relaxed); }

  std::size_t used() const { return used_.load(std::memory_order_relaxed); }
  std::size_t limit() const { return limit_; }
  const std::string& flag() const { return flag_; }

 private:
  const std::size_t limit_;
  const std::string flag_;
  std::atomic<std::size_t> used_{0};
};

}  // namespace ts::net
