// Cooperative checkpoints for long computations. A computation that may run for long (a sweep's
// departures, a walk's data intervals) calls Checkpoint() between its pieces. Whoever runs it (the
// server's fair scheduler, server/work) installs a CheckpointHandler for the thread with a
// ScopedCheckpoint; there a checkpoint may pause the computation while another client's waiting work
// runs, and says whether it should go on: false when nobody waits for its answer any more (the client
// left), and the computation then returns Cancelled(). With no handler installed, Checkpoint() only
// returns true.
//
// A checkpoint may block: call it with no lock held, and never from a callback others wait on.
// Thread-safety: the handler is per thread; a handler is called only on the thread that installed it.
#pragma once

#include "ts/status.h"

namespace ts {

class CheckpointHandler {
 public:
  // Called at each checkpoint of the thread's computation; false: stop it.
  virtual bool OnCheckpoint() = 0;

 protected:
  ~CheckpointHandler() = default;
};

namespace internal {
inline thread_local CheckpointHandler* checkpoint_handler = nullptr;
}  // namespace internal

// True: go on. False: the computation's result is no longer wanted; return Cancelled().
inline bool Checkpoint() {
  CheckpointHandler* handler = internal::checkpoint_handler;
  return handler == nullptr || handler->OnCheckpoint();
}

// The status a cancelled computation returns.
inline Status Cancelled() {
  return Status::Unavailable("the work was cancelled: the client that asked for it has gone");
}

// Installs `handler` for this thread while in scope (restoring the one before).
class ScopedCheckpoint {
 public:
  explicit ScopedCheckpoint(CheckpointHandler* handler) : previous_(internal::checkpoint_handler) {
    internal::checkpoint_handler = handler;
  }
  ~ScopedCheckpoint() { internal::checkpoint_handler = previous_; }
  ScopedCheckpoint(const ScopedCheckpoint&) = delete;
  ScopedCheckpoint& operator=(const ScopedCheckpoint&) = delete;

 private:
  CheckpointHandler* previous_;
};

}  // namespace ts
