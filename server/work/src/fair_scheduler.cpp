#include "ts/work/fair_scheduler.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "ts/checkpoint.h"

namespace ts::work {
namespace {

using Clock = std::chrono::steady_clock;

struct Entry {
  Task run;
  Task dropped;
};

void DropAll(std::deque<Entry>& entries) {
  for (Entry& e : entries) {
    if (e.dropped) e.dropped();
  }
  entries.clear();
}

}  // namespace

// One client. Guarded by Shared::mu, except `cancelled`, which checkpoints read without it.
struct Client {
  std::deque<Entry> queued;
  std::size_t running = 0;
  std::int64_t runtime_ns = 0;  // virtual runtime: computing time charged, normalised on joining
  std::uint64_t joined = 0;     // when it last became busy (a sequence number): ties go to the earlier
  bool busy = false;            // in Shared::busy (something queued or running)
  std::atomic<bool> cancelled{false};
};

// A task being carried by a thread; the thread's checkpoint handler while it runs.
struct Runner final : CheckpointHandler {
  Runner(FairScheduler::Shared& s, std::shared_ptr<Client> c) : shared(s), client(std::move(c)) {}
  bool OnCheckpoint() override;

  FairScheduler::Shared& shared;
  std::shared_ptr<Client> client;
  std::condition_variable granted_cv;
  bool granted = false;
  bool stopped = false;  // a checkpoint told it to stop
  Clock::time_point slice_start;
};

struct FairScheduler::Shared {
  explicit Shared(SchedulerOptions o) : options(o) {
    options.run_slots = std::max<std::size_t>(1, options.run_slots);
    if (options.threads == 0) options.threads = 4 * options.run_slots + 8;
    options.threads = std::max(options.threads, options.run_slots + kReservedThreads + 1);
    if (options.per_client_running == 0) options.per_client_running = options.run_slots;
    free_slots = options.run_slots;
    idle_threads = options.threads;
  }

  SchedulerOptions options;
  mutable std::mutex mu;
  std::condition_variable work_cv;
  std::vector<std::shared_ptr<Client>> busy;  // clients with work queued or running
  std::vector<Runner*> waiting;                // runners waiting for a slot
  std::size_t free_slots = 0;
  std::size_t idle_threads = 0;
  std::uint64_t next_join = 0;
  bool stopping = false;
  SchedulerStats stats;
  std::vector<std::thread> threads;

  std::int64_t Bonus() const { return 10 * std::chrono::duration_cast<std::chrono::nanoseconds>(options.quantum).count(); }

  // `c` becomes busy: it joins at the least runtime of the busy clients, less the bonus.
  void JoinLocked(const std::shared_ptr<Client>& c) {
    if (c->busy) return;
    std::int64_t least = std::numeric_limits<std::int64_t>::max();
    for (const auto& b : busy) least = std::min(least, b->runtime_ns);
    if (!busy.empty()) c->runtime_ns = std::max(c->runtime_ns, least - Bonus());
    c->busy = true;
    c->joined = next_join++;
    busy.push_back(c);
  }
  void LeaveIfIdleLocked(const std::shared_ptr<Client>& c) {
    if (!c->busy || !c->queued.empty() || c->running > 0) return;
    c->busy = false;
    busy.erase(std::find(busy.begin(), busy.end(), c));
  }
  static bool Before(const Client& a, const Client& b) {
    return a.runtime_ns != b.runtime_ns ? a.runtime_ns < b.runtime_ns : a.joined < b.joined;
  }

  // The client whose next task a free thread should start, or null.
  std::shared_ptr<Client> PickLocked() const {
    std::shared_ptr<Client> best;
    for (const auto& c : busy) {
      if (c->queued.empty() || c->running >= options.per_client_running) continue;
      if (c->running > 0 && idle_threads <= kReservedThreads) continue;
      if (!best || Before(*c, *best)) best = c;
    }
    return best;
  }
  std::vector<Runner*>::iterator BestWaiterLocked() {
    // A cancelled client's task first: it only unwinds, and gives its thread back.
    return std::min_element(waiting.begin(), waiting.end(), [](const Runner* a, const Runner* b) {
      const bool ca = a->client->cancelled.load(), cb = b->client->cancelled.load();
      return ca != cb ? ca : Before(*a->client, *b->client);
    });
  }
  void GrantLocked(std::vector<Runner*>::iterator w) {
    Runner* r = *w;
    waiting.erase(w);
    r->granted = true;
    r->granted_cv.notify_one();
  }
  // Waits, under `lock`, until `r` holds a slot.
  void AcquireSlotLocked(Runner& r, std::unique_lock<std::mutex>& lock) {
    if (free_slots > 0 && waiting.empty()) {
      --free_slots;
      return;
    }
    r.granted = false;
    waiting.push_back(&r);
    r.granted_cv.wait(lock, [&] { return r.granted; });
  }
  void ReleaseSlotLocked() {
    if (!waiting.empty())
      GrantLocked(BestWaiterLocked());
    else
      ++free_slots;
  }
  void Charge(Runner& r, Clock::time_point now) {
    r.client->runtime_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(now - r.slice_start).count();
    r.slice_start = now;
  }

  void Post(const std::shared_ptr<Client>& c, Entry e) {
    {
      std::lock_guard lock(mu);
      if (!stopping && !c->cancelled.load()) {
        JoinLocked(c);
        c->queued.push_back(std::move(e));
        work_cv.notify_one();
        return;
      }
      ++stats.tasks_dropped;
    }
    if (e.dropped) e.dropped();
  }

  void Cancel(const std::shared_ptr<Client>& c) {
    std::deque<Entry> dropped;
    {
      std::lock_guard lock(mu);
      c->cancelled.store(true);
      dropped.swap(c->queued);
      stats.tasks_dropped += dropped.size();
      LeaveIfIdleLocked(c);
    }
    DropAll(dropped);
  }

  void Carry() {
    std::unique_lock lock(mu);
    for (;;) {
      std::shared_ptr<Client> c = PickLocked();
      if (!c) {
        if (stopping) return;
        work_cv.wait(lock);
        continue;
      }
      Entry e = std::move(c->queued.front());
      c->queued.pop_front();
      ++c->running;
      --idle_threads;
      Runner runner(*this, c);
      AcquireSlotLocked(runner, lock);
      lock.unlock();
      runner.slice_start = Clock::now();
      {
        ScopedCheckpoint scope(&runner);
        try {
          e.run();
        } catch (...) {
          // Tasks answer their own errors; one that still throws (bad_alloc) must not end a thread.
        }
      }
      e = Entry{};  // what the task held goes outside the lock
      lock.lock();
      Charge(runner, Clock::now());
      ++stats.tasks_run;
      if (runner.stopped) ++stats.tasks_stopped;
      --c->running;
      ++idle_threads;
      LeaveIfIdleLocked(c);
      ReleaseSlotLocked();
      // This thread looks for work itself; another may now be able to start one more.
      if (PickLocked()) work_cv.notify_one();
    }
  }
};

bool Runner::OnCheckpoint() {
  if (client->cancelled.load(std::memory_order_relaxed)) {
    stopped = true;
    return false;
  }
  const Clock::time_point now = Clock::now();
  if (now - slice_start < shared.options.quantum) return true;
  std::unique_lock lock(shared.mu);
  shared.Charge(*this, now);
  if (!shared.waiting.empty()) {
    const auto best = shared.BestWaiterLocked();
    if (FairScheduler::Shared::Before(*(*best)->client, *client)) {
      ++shared.stats.handovers;
      shared.GrantLocked(best);
      granted = false;
      shared.waiting.push_back(this);
      granted_cv.wait(lock, [&] { return granted; });
      slice_start = Clock::now();
    }
  }
  if (client->cancelled.load()) {
    stopped = true;
    return false;
  }
  return true;
}

namespace {

class ScheduledLane final : public Lane {
 public:
  explicit ScheduledLane(std::weak_ptr<FairScheduler::Shared> shared)
      : shared_(std::move(shared)), client_(std::make_shared<Client>()) {}

  void Post(Task run, Task dropped) override {
    if (auto s = shared_.lock()) {
      s->Post(client_, Entry{std::move(run), std::move(dropped)});
      return;
    }
    if (dropped) dropped();
  }
  void Cancel() override {
    if (auto s = shared_.lock()) {
      s->Cancel(client_);
      return;
    }
    client_->cancelled.store(true);
  }

 private:
  std::weak_ptr<FairScheduler::Shared> shared_;
  std::shared_ptr<Client> client_;
};

}  // namespace

FairScheduler::FairScheduler(SchedulerOptions options) : shared_(std::make_shared<Shared>(options)) {
  for (std::size_t i = 0; i < shared_->options.threads; ++i)
    shared_->threads.emplace_back([s = shared_.get()] { s->Carry(); });
}

FairScheduler::~FairScheduler() { Stop(false); }

std::shared_ptr<Lane> FairScheduler::OpenLane() { return std::make_shared<ScheduledLane>(shared_); }

LaneFactory FairScheduler::Lanes() {
  return [weak = std::weak_ptr<Shared>(shared_)]() -> std::shared_ptr<Lane> { return std::make_shared<ScheduledLane>(weak); };
}

void FairScheduler::Stop(bool drain) {
  std::deque<Entry> dropped;
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(shared_->mu);
    if (shared_->threads.empty()) return;
    shared_->stopping = true;
    if (!drain) {
      for (const auto& c : shared_->busy) {
        for (Entry& e : c->queued) dropped.push_back(std::move(e));
        c->queued.clear();
      }
      shared_->stats.tasks_dropped += dropped.size();
    }
    threads.swap(shared_->threads);
    shared_->work_cv.notify_all();
  }
  DropAll(dropped);
  for (auto& t : threads) t.join();
}

SchedulerStats FairScheduler::stats() const {
  std::lock_guard lock(shared_->mu);
  return shared_->stats;
}

}  // namespace ts::work
