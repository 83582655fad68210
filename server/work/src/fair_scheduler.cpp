#include "ts/work/fair_scheduler.h"

#include <algorithm>
#include <atomic>
#include <deque>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include "ts/checkpoint.h"
#include "ts/mutex.h"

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
  ts::CondVar granted_cv;
  bool granted = false;
  bool stopped = false;  // a checkpoint told it to stop
  Clock::time_point held_since;  // when it got its slot
  Clock::time_point charged_at;  // computing time before this is charged to the client
  Clock::time_point checked_at;  // the last checkpoint that looked at the waiters
  void Began() { held_since = charged_at = checked_at = Clock::now(); }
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
  // Also guards the Clients and Runners, which the analysis cannot see (their members are
  // another object's).
  mutable ts::Mutex mu;
  ts::CondVar work_cv;
  std::vector<std::shared_ptr<Client>> busy GUARDED_BY(mu);  // clients with work queued or running
  std::vector<Runner*> waiting GUARDED_BY(mu);                // runners waiting for a slot
  std::atomic<std::size_t> waiting_count{0};   // waiting.size(), read by checkpoints without the lock
  std::size_t free_slots GUARDED_BY(mu) = 0;
  std::size_t idle_threads GUARDED_BY(mu) = 0;
  std::uint64_t next_join GUARDED_BY(mu) = 0;
  // The least runtime of the busy clients when one last joined, never decreasing (CFS's
  // min_vruntime): a new or returning client starts from it, not from zero.
  std::int64_t floor_ns GUARDED_BY(mu) = 0;
  bool stopping GUARDED_BY(mu) = false;
  SchedulerStats stats GUARDED_BY(mu);
  std::vector<std::thread> threads;

  std::int64_t Bonus() const { return 10 * std::chrono::duration_cast<std::chrono::nanoseconds>(options.quantum).count(); }

  // `c` becomes busy: it joins at the least runtime of the busy clients (or the floor, when none
  // is), less the bonus.
  void JoinLocked(const std::shared_ptr<Client>& c) REQUIRES(mu) {
    if (c->busy) return;
    if (!busy.empty()) {
      std::int64_t least = std::numeric_limits<std::int64_t>::max();
      for (const auto& b : busy) least = std::min(least, b->runtime_ns);
      floor_ns = std::max(floor_ns, least);
    }
    c->runtime_ns = std::max(c->runtime_ns, floor_ns - Bonus());
    c->busy = true;
    c->joined = next_join++;
    busy.push_back(c);
  }
  void LeaveIfIdleLocked(const std::shared_ptr<Client>& c) REQUIRES(mu) {
    if (!c->busy || !c->queued.empty() || c->running > 0) return;
    c->busy = false;
    busy.erase(std::find(busy.begin(), busy.end(), c));
    if (busy.empty()) floor_ns = std::max(floor_ns, c->runtime_ns);
  }
  static bool Before(const Client& a, const Client& b) {
    return a.runtime_ns != b.runtime_ns ? a.runtime_ns < b.runtime_ns : a.joined < b.joined;
  }

  // The client whose next task a free thread should start, or null.
  std::shared_ptr<Client> PickLocked() const REQUIRES(mu) {
    std::shared_ptr<Client> best;
    for (const auto& c : busy) {
      if (c->queued.empty() || c->running >= options.per_client_running) continue;
      if (c->running > 0 && idle_threads <= kReservedThreads) continue;
      if (!best || Before(*c, *best)) best = c;
    }
    return best;
  }
  std::vector<Runner*>::iterator BestWaiterLocked() REQUIRES(mu) {
    // A cancelled client's task first: it only unwinds, and gives its thread back.
    return std::min_element(waiting.begin(), waiting.end(), [](const Runner* a, const Runner* b) {
      const bool ca = a->client->cancelled.load(), cb = b->client->cancelled.load();
      return ca != cb ? ca : Before(*a->client, *b->client);
    });
  }
  void GrantLocked(std::vector<Runner*>::iterator w) REQUIRES(mu) {
    Runner* r = *w;
    waiting.erase(w);
    waiting_count.store(waiting.size(), std::memory_order_relaxed);
    r->granted = true;
    r->granted_cv.notify_one();
  }
  // Waits, under `lock`, until `r` holds a slot.
  void AcquireSlotLocked(Runner& r, ts::MutexLock& lock) REQUIRES(mu) {
    if (free_slots > 0 && waiting.empty()) {
      --free_slots;
      return;
    }
    WaitForSlotLocked(r, lock);
  }
  void WaitForSlotLocked(Runner& r, ts::MutexLock& lock) REQUIRES(mu) {
    r.granted = false;
    waiting.push_back(&r);
    waiting_count.store(waiting.size(), std::memory_order_relaxed);
    r.granted_cv.wait(lock, [&] { return r.granted; });
  }
  void ReleaseSlotLocked() REQUIRES(mu) {
    if (!waiting.empty())
      GrantLocked(BestWaiterLocked());
    else
      ++free_slots;
  }
  void Charge(Runner& r, Clock::time_point now) {
    r.client->runtime_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(now - r.charged_at).count();
    r.charged_at = now;
  }
  std::int64_t QuantumNs() const { return std::chrono::duration_cast<std::chrono::nanoseconds>(options.quantum).count(); }

  void Post(const std::shared_ptr<Client>& c, Entry e) {
    {
      ts::MutexLock lock(mu);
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
      ts::MutexLock lock(mu);
      c->cancelled.store(true);
      dropped.swap(c->queued);
      stats.tasks_dropped += dropped.size();
      LeaveIfIdleLocked(c);
    }
    DropAll(dropped);
  }

  void Carry() {
    ts::MutexLock lock(mu);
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
      runner.Began();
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
  // Within its quantum a task looks at the waiters only every tenth of one, and hands over only to
  // a client a whole quantum behind it (one that was idle: a probe); after it, to any client behind.
  const Clock::time_point now = Clock::now();
  const auto quantum = shared.options.quantum;
  if (now - checked_at < quantum / 10) return true;
  const bool quantum_over = now - held_since >= quantum;
  if (!quantum_over && shared.waiting_count.load(std::memory_order_relaxed) == 0) return true;
  checked_at = now;
  ts::MutexLock lock(shared.mu);
  shared.Charge(*this, now);
  if (!shared.waiting.empty()) {
    const auto best = shared.BestWaiterLocked();
    const Client& other = *(*best)->client;
    const bool hand_over = quantum_over ? FairScheduler::Shared::Before(other, *client)
                                        : other.runtime_ns + shared.QuantumNs() < client->runtime_ns;
    if (hand_over || other.cancelled.load()) {
      ++shared.stats.handovers;
      shared.GrantLocked(best);
      shared.WaitForSlotLocked(*this, lock);
      Began();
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
    ts::MutexLock lock(shared_->mu);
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
  ts::MutexLock lock(shared_->mu);
  return shared_->stats;
}

}  // namespace ts::work
