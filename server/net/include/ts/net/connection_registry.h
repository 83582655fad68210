// The connection registry: every live session, so that shutdown can drain or stop them all and wait
// for them to finish. Holds weak references (sessions own themselves through their pending
// operations); calls into sessions happen after the lock is released, like Beast's chat-multi
// shared_state.
//
// Thread-safety: every method may be called from any thread.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

#include "ts/mutex.h"

namespace ts::net {

class Session;

class ConnectionRegistry {
 public:
  ConnectionRegistry() = default;
  ConnectionRegistry(const ConnectionRegistry&) = delete;
  ConnectionRegistry& operator=(const ConnectionRegistry&) = delete;

  enum class Added { kYes, kClosed, kFull };
  // Tracks `session`: kYes; not tracked: kClosed once DrainAll or StopAll has been called, kFull
  // when `max_sessions` (0: no limit) are tracked already.
  Added Add(const std::shared_ptr<Session>& session, std::size_t max_sessions = 0);
  // Forgets `session`; a no-op when it is not tracked.
  void Remove(const Session* session);
  std::size_t size() const;

  // Refuses new sessions, then asks each live one to finish its in-flight replies and close.
  void DrainAll();
  // Refuses new sessions, then closes each live one now.
  void StopAll();
  // Asks each live session to check its token again (Session::Reauthenticate): after the server
  // reread its tokens file. New sessions are still taken.
  void ReauthenticateAll();
  // Blocks until no session is tracked or `deadline` passes; whether none is left.
  bool WaitUntilEmpty(std::chrono::steady_clock::time_point deadline);

 private:
  std::vector<std::shared_ptr<Session>> Live() EXCLUDES(mu_);
  // Refuses new sessions, then Live().
  std::vector<std::shared_ptr<Session>> Snapshot() EXCLUDES(mu_);

  mutable ts::Mutex mu_;
  ts::CondVar emptied_;
  std::map<const Session*, std::weak_ptr<Session>> sessions_ GUARDED_BY(mu_);
  bool closed_ GUARDED_BY(mu_) = false;
};

}  // namespace ts::net
