// The server's request workers, fair between clients. Each client (a connection) has a lane; its
// tasks run in the order posted, at most `per_client_running` at once. Free threads take the next
// task from the client that has had the least computing time (its "virtual runtime", as Linux's
// CFS keeps it), so a client with sixteen sweeps queued waits behind its own queue, not in front of
// another client's probe. A client that was idle (or is new) joins at the least runtime of the busy
// ones (when none is busy, of the last one busy), less a small bonus: a first request is served
// next, yet a returning client cannot claim back what it did not use, and a new one does not start
// from zero ahead of everyone who has computed before.
//
// At most `run_slots` tasks compute at once (the cores the server may use). A task that holds a
// slot for longer than `quantum` hands it, at its next checkpoint (ts/checkpoint.h), to a waiting
// task of a client with less runtime, and waits for it back; within its quantum it hands over only
// to a client a whole quantum behind it (one that was idle), looking every tenth of a quantum. So
// long queries (sweeps, large doses) run in pieces, and a one-point probe waits about a tenth of a
// quantum plus one piece. A task of a
// cancelled lane stops at its next checkpoint (Checkpoint() returns false); its queued tasks are
// dropped without running.
//
// Threads: `threads` carry the tasks; a task paused at a checkpoint keeps its thread, so a client
// with work running may start another only while more than kReservedThreads are free: a client
// with nothing running always finds a thread while fewer than threads - kReservedThreads clients
// compute at once.
//
// Thread-safety: every method may be called from any thread. Lifetime: Stop (or the destructor)
// joins the threads; lanes may outlive the scheduler (their posts are then dropped).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "ts/work/lane.h"

namespace ts::work {

struct SchedulerOptions {
  std::size_t run_slots = 2;           // tasks computing at once; 0: 1
  std::size_t threads = 0;             // 0: 4 * run_slots + 8
  std::size_t per_client_running = 0;  // tasks of one client started at once; 0: run_slots
  std::chrono::microseconds quantum{5'000};
};

struct SchedulerStats {
  std::uint64_t tasks_run = 0;      // started and finished (also those that stopped when cancelled)
  std::uint64_t tasks_dropped = 0;  // queued when their lane was cancelled (or the scheduler stopped)
  std::uint64_t tasks_stopped = 0;  // stopped at a checkpoint because their lane was cancelled
  std::uint64_t handovers = 0;      // slots handed over at a checkpoint
};

class FairScheduler {
 public:
  static constexpr std::size_t kReservedThreads = 2;

  explicit FairScheduler(SchedulerOptions options = {});
  ~FairScheduler();
  FairScheduler(const FairScheduler&) = delete;
  FairScheduler& operator=(const FairScheduler&) = delete;

  // A new client's lane.
  std::shared_ptr<Lane> OpenLane();
  LaneFactory Lanes();

  // Stops taking work and joins the threads. `drain`: what is queued still runs first; otherwise it
  // is dropped (its `dropped` called) and only running tasks finish. Idempotent; not from a task.
  void Stop(bool drain);

  SchedulerStats stats() const;

  struct Shared;

 private:
  std::shared_ptr<Shared> shared_;
};

}  // namespace ts::work
