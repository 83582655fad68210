#include "ts/work/fair_scheduler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "ts/checkpoint.h"

namespace ts::work {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Computes for `d` of wall time, calling Checkpoint() about every 100 us as a sweep does between
// departures; false when a checkpoint said stop.
bool Compute(Clock::duration d) {
  const auto end = Clock::now() + d;
  while (Clock::now() < end) {
    const auto piece = Clock::now() + 100us;
    while (Clock::now() < piece) {
    }
    if (!Checkpoint()) return false;
  }
  return true;
}

// A gate a task waits at until the test opens it (no busy loop).
class Gate {
 public:
  void Open() {
    std::lock_guard lock(mu_);
    open_ = true;
    cv_.notify_all();
  }
  void Wait() {
    std::unique_lock lock(mu_);
    cv_.wait(lock, [&] { return open_; });
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool open_ = false;
};

// Posts to `lane` a task that holds its slot until `release` opens, and waits until it runs.
void Occupy(Lane& lane, Gate& release) {
  auto started = std::make_shared<Gate>();
  lane.Post([started, &release] {
    started->Open();
    release.Wait();
  });
  started->Wait();
}

TEST(FairSchedulerTest, RunsEveryPostedTaskOnce) {
  FairScheduler scheduler({.run_slots = 2});
  std::atomic<int> ran{0};
  std::vector<std::shared_ptr<Lane>> lanes{scheduler.OpenLane(), scheduler.OpenLane(), scheduler.OpenLane()};
  for (int i = 0; i < 300; ++i) lanes[static_cast<std::size_t>(i) % lanes.size()]->Post([&] { ++ran; });
  scheduler.Stop(/*drain=*/true);
  EXPECT_EQ(ran.load(), 300);
  EXPECT_EQ(scheduler.stats().tasks_run, 300u);
}

TEST(FairSchedulerTest, OneClientsTasksStartInTheOrderPosted) {
  FairScheduler scheduler({.run_slots = 2, .per_client_running = 1});
  auto lane = scheduler.OpenLane();
  std::mutex mu;
  std::vector<int> order;
  for (int i = 0; i < 50; ++i) {
    lane->Post([&, i] {
      std::lock_guard lock(mu);
      order.push_back(i);
    });
  }
  scheduler.Stop(/*drain=*/true);
  ASSERT_EQ(order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

// One slot, one task at a time, held by a task of `lane` until `release` opens; `Queue(n)` then
// queues n tasks behind it that count whether they ran or were dropped.
class OccupiedLaneTest : public ::testing::Test {
 protected:
  void SetUp() override { Occupy(*lane, release); }
  void Queue(int n) {
    for (int i = 0; i < n; ++i) lane->Post([this] { ++ran; }, [this] { ++dropped; });
  }

  FairScheduler scheduler{{.run_slots = 1, .per_client_running = 1}};
  std::shared_ptr<Lane> lane = scheduler.OpenLane();
  Gate release;
  std::atomic<int> ran{0}, dropped{0};
};

TEST_F(OccupiedLaneTest, CancelDropsQueuedTasksAndCallsTheirDrop) {
  Queue(10);
  lane->Cancel();
  EXPECT_EQ(dropped.load(), 10);
  Queue(1);  // after the cancel: dropped at once
  EXPECT_EQ(dropped.load(), 11);
  release.Open();
  scheduler.Stop(/*drain=*/true);
  EXPECT_EQ(ran.load(), 0);
  EXPECT_EQ(scheduler.stats().tasks_dropped, 11u);
}

TEST(FairSchedulerTest, CancelStopsARunningTaskAtItsNextCheckpoint) {
  FairScheduler scheduler({.run_slots = 1});
  auto lane = scheduler.OpenLane();
  std::promise<bool> finished;
  Gate started;
  lane->Post([&] {
    started.Open();
    finished.set_value(Compute(60s));
  });
  started.Wait();
  const auto cancelled_at = Clock::now();
  lane->Cancel();
  auto result = finished.get_future();
  ASSERT_EQ(result.wait_for(5s), std::future_status::ready);
  EXPECT_FALSE(result.get());
  EXPECT_LT(Clock::now() - cancelled_at, 1s);
  scheduler.Stop(/*drain=*/true);
  EXPECT_EQ(scheduler.stats().tasks_stopped, 1u);
}

TEST(FairSchedulerTest, ANewClientsTaskRunsBeforeABusyClientsQueue) {
  // One slot; a client with twenty 50 ms computations queued, then another client's one task: it
  // starts within a few quanta (2 ms each; the bound leaves room for a loaded machine), not after
  // the whole second of the queue.
  FairScheduler scheduler({.run_slots = 1, .quantum = 2ms});
  auto busy = scheduler.OpenLane();
  std::atomic<int> busy_done{0};
  for (int i = 0; i < 20; ++i) busy->Post([&] {
    Compute(50ms);
    ++busy_done;
  });
  std::this_thread::sleep_for(20ms);
  auto light = scheduler.OpenLane();
  const auto posted = Clock::now();
  std::promise<Clock::time_point> ran;
  light->Post([&] { ran.set_value(Clock::now()); });
  auto when = ran.get_future();
  ASSERT_EQ(when.wait_for(5s), std::future_status::ready);
  const auto waited = when.get() - posted;
  EXPECT_LT(waited, 250ms) << std::chrono::duration<double, std::milli>(waited).count() << " ms";
  EXPECT_LT(busy_done.load(), 5);
  busy->Cancel();
  scheduler.Stop(/*drain=*/true);
  EXPECT_GT(scheduler.stats().handovers, 0u);
}

TEST(FairSchedulerTest, AClientThatComputedAloneIsNotBehindANewcomer) {
  // A computes 200 ms alone; then a new client B queues a second of work; A's next small task
  // starts within a few quanta, not after B has caught up A's 200 ms.
  FairScheduler scheduler({.run_slots = 1, .quantum = 2ms});
  auto a = scheduler.OpenLane(), b = scheduler.OpenLane();
  std::promise<void> alone;
  a->Post([&] {
    Compute(200ms);
    alone.set_value();
  });
  alone.get_future().wait();
  std::this_thread::sleep_for(5ms);  // A has gone idle
  for (int i = 0; i < 20; ++i) b->Post([] { Compute(50ms); });
  std::this_thread::sleep_for(20ms);
  const auto posted = Clock::now();
  std::promise<Clock::time_point> ran;
  a->Post([&] { ran.set_value(Clock::now()); });
  auto when = ran.get_future();
  ASSERT_EQ(when.wait_for(5s), std::future_status::ready);
  const auto waited = when.get() - posted;
  EXPECT_LT(waited, 120ms) << std::chrono::duration<double, std::milli>(waited).count() << " ms";
  b->Cancel();
  scheduler.Stop(/*drain=*/true);
}

TEST(FairSchedulerTest, BusyClientsShareTheSlotsInTurn) {
  // Two clients with the same work on one slot progress together: neither finishes its queue
  // before the other has done most of its own.
  FairScheduler scheduler({.run_slots = 1, .quantum = 1ms});
  auto a = scheduler.OpenLane(), b = scheduler.OpenLane();
  std::atomic<int> done_a{0}, done_b{0};
  std::atomic<int> b_when_a_finished{-1};
  for (int i = 0; i < 10; ++i) {
    a->Post([&, i] {
      Compute(5ms);
      ++done_a;
      if (i == 9) b_when_a_finished = done_b.load();
    });
    b->Post([&] {
      Compute(5ms);
      ++done_b;
    });
  }
  scheduler.Stop(/*drain=*/true);
  EXPECT_EQ(done_a.load(), 10);
  EXPECT_EQ(done_b.load(), 10);
  EXPECT_GE(b_when_a_finished.load(), 7);
}

TEST_F(OccupiedLaneTest, StopWithoutDrainDropsWhatIsQueued) {
  Queue(5);
  std::thread stopper([&] { scheduler.Stop(/*drain=*/false); });
  std::this_thread::sleep_for(20ms);
  release.Open();
  stopper.join();
  EXPECT_EQ(ran.load(), 0);
  EXPECT_EQ(dropped.load(), 5);
}

TEST(FairSchedulerTest, LanePostsAfterTheSchedulerStoppedAreDropped) {
  auto scheduler = std::make_unique<FairScheduler>(SchedulerOptions{.run_slots = 1});
  auto lane = scheduler->OpenLane();
  scheduler->Stop(/*drain=*/true);
  int dropped = 0;
  lane->Post([] {}, [&] { ++dropped; });
  scheduler.reset();
  lane->Post([] {}, [&] { ++dropped; });  // the scheduler is gone
  EXPECT_EQ(dropped, 2);
}

TEST(FairSchedulerTest, CheckpointWithoutASchedulerGoesOn) { EXPECT_TRUE(Checkpoint()); }

}  // namespace
}  // namespace ts::work
