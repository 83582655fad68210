// The difference section's questions to the server (Client::Difference), on a background thread
// with its own Client so that drawing never waits: the render thread posts a request (one waiting
// to start is replaced: only the newest plane and time matter) and reads the latest answer.
//
// Thread-safety: every method may be called from any thread.
// Failure: a failed connect or query is the answer's Status (a server that does not know the
// request yet answers an error, shown as it is); the connection is made again after a broken one.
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

struct DifferenceAnswer {
  std::uint64_t serial = 0;  // 1 for the first request, counting up
  client::DifferenceRequest request;
  Status status;  // OK: result holds the server's answer
  client::DifferenceResult result;
};

class DifferenceWorker {
 public:
  DifferenceWorker(std::string host, std::uint16_t port, client::TlsOptions tls = {});
  ~DifferenceWorker();  // stops and joins the thread; a query in flight is finished first
  DifferenceWorker(const DifferenceWorker&) = delete;
  DifferenceWorker& operator=(const DifferenceWorker&) = delete;

  // Returns the serial the answer will carry.
  std::uint64_t Ask(client::DifferenceRequest request);
  std::optional<DifferenceAnswer> answer() const;
  // Waits until the answer with `serial` (or a later one) is there.
  std::optional<DifferenceAnswer> WaitFor(std::uint64_t serial, std::chrono::milliseconds timeout) const;

 private:
  void Run();

  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;

  mutable ts::Mutex mutex_;
  mutable ts::CondVar changed_;
  std::optional<client::DifferenceRequest> next_ GUARDED_BY(mutex_);
  std::uint64_t serial_ GUARDED_BY(mutex_) = 0;  // of the newest request
  std::optional<DifferenceAnswer> answer_ GUARDED_BY(mutex_);
  bool stop_ GUARDED_BY(mutex_) = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ts::viewer
