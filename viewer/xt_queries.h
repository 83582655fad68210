// The analysis panels' questions to the server (issue 18): the smoke front along a line
// (Client::Front) and a point's history (Client::History), asked on one background thread with its
// own Client, so that drawing never waits. The render thread posts a request and reads the newest
// answer when it is there; a request posted while one of the same kind waits to start replaces it
// (only the newest matters). Answers are shared, immutable: a front is megabytes, read every frame.
//
// Thread-safety: every method may be called from any thread.
// Failure: a failed connect or query is the answer's Status (a server without the analysis requests
// answers with its unknown-request error); the connection is made again after a broken one.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "ts/client/client.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::viewer {

struct FrontAnswer {
  std::uint64_t serial = 0;  // 1 for the first request, counting up
  client::FrontRequest request;
  Status status;  // OK: result holds the server's answer
  client::FrontResult result;
};

struct HistoryAnswer {
  std::uint64_t serial = 0;
  client::HistoryRequest request;
  Status status;
  client::HistoryResult result;
};

class AnalysisWorker {
 public:
  AnalysisWorker(std::string host, std::uint16_t port, client::TlsOptions tls = {});
  ~AnalysisWorker();  // stops and joins the thread; a query in flight is finished first
  AnalysisWorker(const AnalysisWorker&) = delete;
  AnalysisWorker& operator=(const AnalysisWorker&) = delete;

  // The serial the answer will carry.
  std::uint64_t AskFront(client::FrontRequest request);
  std::uint64_t AskHistory(client::HistoryRequest request);

  std::shared_ptr<const FrontAnswer> front() const;
  std::shared_ptr<const HistoryAnswer> history() const;

  // Waits until the answer with `serial` (or a later one) is there; null after `timeout`.
  std::shared_ptr<const FrontAnswer> WaitForFront(std::uint64_t serial, std::chrono::milliseconds timeout) const;
  std::shared_ptr<const HistoryAnswer> WaitForHistory(std::uint64_t serial, std::chrono::milliseconds timeout) const;

 private:
  void Run();
  Status EnsureConnected(std::unique_ptr<client::Client>& client) const;

  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;

  mutable ts::Mutex mutex_;
  mutable ts::CondVar changed_;
  std::optional<client::FrontRequest> next_front_ GUARDED_BY(mutex_);
  std::optional<client::HistoryRequest> next_history_ GUARDED_BY(mutex_);
  std::uint64_t front_serial_ GUARDED_BY(mutex_) = 0, history_serial_ GUARDED_BY(mutex_) = 0;
  std::shared_ptr<const FrontAnswer> front_ GUARDED_BY(mutex_);
  std::shared_ptr<const HistoryAnswer> history_ GUARDED_BY(mutex_);
  bool stop_ GUARDED_BY(mutex_) = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ts::viewer
