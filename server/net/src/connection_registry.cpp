#include "ts/net/connection_registry.h"

#include "ts/net/session.h"

namespace ts::net {

ConnectionRegistry::Added ConnectionRegistry::Add(const std::shared_ptr<Session>& session, std::size_t max_sessions) {
  ts::MutexLock lock(mu_);
  if (closed_) return Added::kClosed;
  if (max_sessions > 0 && sessions_.size() >= max_sessions) return Added::kFull;
  sessions_[session.get()] = session;
  return Added::kYes;
}

void ConnectionRegistry::Remove(const Session* session) {
  ts::MutexLock lock(mu_);
  if (sessions_.erase(session) > 0 && sessions_.empty()) emptied_.notify_all();
}

std::size_t ConnectionRegistry::size() const {
  ts::MutexLock lock(mu_);
  return sessions_.size();
}

std::vector<std::shared_ptr<Session>> ConnectionRegistry::Snapshot() {
  {
    ts::MutexLock lock(mu_);
    closed_ = true;
  }
  return Live();
}

void ConnectionRegistry::ReauthenticateAll() {
  for (const auto& s : Live()) s->Reauthenticate();
}

std::vector<std::shared_ptr<Session>> ConnectionRegistry::Live() {
  ts::MutexLock lock(mu_);
  std::vector<std::shared_ptr<Session>> live;
  for (const auto& [key, weak] : sessions_) {
    if (auto s = weak.lock()) live.push_back(std::move(s));
  }
  return live;
}

void ConnectionRegistry::DrainAll() {
  for (const auto& s : Snapshot()) s->Drain();
}

void ConnectionRegistry::StopAll() {
  for (const auto& s : Snapshot()) s->Stop();
}

bool ConnectionRegistry::WaitUntilEmpty(std::chrono::steady_clock::time_point deadline) {
  ts::MutexLock lock(mu_);
  return emptied_.wait_until(lock, deadline, [this]() REQUIRES(mu_) { return sessions_.empty(); });
}

}  // namespace ts::net
