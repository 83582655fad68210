#include "ts/stream/ticker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace ts::stream {
namespace {

using namespace std::chrono_literals;

// Records the order callbacks ran in; waits for a count with a generous deadline (a late
// callback is a failure only if it never comes).
class Calls {
 public:
  std::function<void()> Mark(int id) {
    return [this, id] {
      std::lock_guard lock(mu_);
      order_.push_back(id);
    };
  }
  bool WaitFor(std::size_t n) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard lock(mu_);
        if (order_.size() >= n) return true;
      }
      std::this_thread::sleep_for(1ms);
    }
    return false;
  }
  std::vector<int> order() {
    std::lock_guard lock(mu_);
    return order_;
  }

 private:
  std::mutex mu_;
  std::vector<int> order_;
};

TEST(TickerTest, AnEntryBookedWhileNothingIsDueRuns) {
  Ticker ticker;
  Calls calls;
  std::this_thread::sleep_for(5ms);  // the thread is waiting on an empty schedule
  ticker.At(Ticker::Clock::now() + 1ms, calls.Mark(1));
  EXPECT_TRUE(calls.WaitFor(1));
}

TEST(TickerTest, AnEarlierEntryBookedAfterALaterOneRunsFirst) {
  Ticker ticker;
  Calls calls;
  const auto now = Ticker::Clock::now();
  ticker.At(now + 10s, calls.Mark(2));
  std::this_thread::sleep_for(5ms);  // the thread is waiting for the far entry
  ticker.At(now + 20ms, calls.Mark(1));
  ASSERT_TRUE(calls.WaitFor(1));
  EXPECT_EQ(calls.order(), (std::vector<int>{1}));
}

TEST(TickerTest, EntriesRunInTimeOrderWhateverOrderTheyWereBookedIn) {
  Ticker ticker;
  Calls calls;
  const auto now = Ticker::Clock::now();
  ticker.At(now + 30ms, calls.Mark(3));
  ticker.At(now + 10ms, calls.Mark(1));
  ticker.At(now + 40ms, calls.Mark(4));
  ticker.At(now + 20ms, calls.Mark(2));
  ASSERT_TRUE(calls.WaitFor(4));
  EXPECT_EQ(calls.order(), (std::vector<int>{1, 2, 3, 4}));
}

TEST(TickerTest, AnEntryBookedFromACallbackRuns) {
  Ticker ticker;
  Calls calls;
  auto again = calls.Mark(2);
  ticker.At(Ticker::Clock::now(), [&ticker, &calls, again] {
    calls.Mark(1)();
    ticker.At(Ticker::Clock::now() + 1ms, again);
  });
  ASSERT_TRUE(calls.WaitFor(2));
  EXPECT_EQ(calls.order(), (std::vector<int>{1, 2}));
}

TEST(TickerTest, StopDropsWhatIsNotYetDueAndIgnoresLaterBookings) {
  std::atomic<int> ran{0};
  {
    Ticker ticker;
    ticker.At(Ticker::Clock::now() + 10s, [&] { ++ran; });
    ticker.Stop();
    ticker.At(Ticker::Clock::now(), [&] { ++ran; });
  }
  EXPECT_EQ(ran.load(), 0);
}

}  // namespace
}  // namespace ts::stream
