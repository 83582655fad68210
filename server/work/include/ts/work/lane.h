// A client's lane of work: what one connection asks the server to compute, queued in order. Lanes
// are made by a FairScheduler (fair_scheduler.h) or, in tests that run tasks by hand, by DirectLanes
// (direct_lanes.h).
//
// Thread-safety: every method may be called from any thread, also with the caller's locks held
// (a lane calls nothing back from inside Post or Cancel except `dropped` callbacks, see below).
#pragma once

#include <functional>
#include <memory>

namespace ts::work {

using Task = std::function<void()>;

class Lane {
 public:
  virtual ~Lane() = default;
  // Queues `run`. If the lane is cancelled before `run` starts, `dropped` (may be empty) is called
  // instead, exactly once, on the thread that cancels (or that posts, after a cancel); a task is
  // either run or dropped, never both.
  virtual void Post(Task run, Task dropped = {}) = 0;
  // The client has gone: what is queued is dropped (each `dropped` called, outside any lock of the
  // lane's), what is running stops at its next checkpoint (ts/checkpoint.h), later posts are dropped
  // at once. Idempotent.
  virtual void Cancel() = 0;
};

// Makes the lane of a new client.
using LaneFactory = std::function<std::shared_ptr<Lane>()>;

}  // namespace ts::work
