// The feeders' link to the server (`live-create`, `ingest`, `replay`, `live-close`). For the feeders
// (`retry`) each request is retried while the server cannot be reached (a restart, a network break),
// reconnecting with a back-off from 0.25 s doubling to 5 s and saying so on `err`, so that an
// unacknowledged batch is sent again until the server takes it (rows it had already stored come back
// as duplicates). Any other refusal (no write token, a bad row, an unknown experiment) is returned at
// once. Not thread-safe: one feeder, one thread.
#pragma once

#include <chrono>
#include <functional>
#include <ostream>
#include <string>

#include "client_source.h"
#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::cli {

struct BackOff {
  std::chrono::milliseconds first{250};
  std::chrono::milliseconds longest{5000};
};

class LiveLink {
 public:
  // `source` must be a Remote one and outlive the link. Without `retry` an unreachable server is
  // the error at once (the one-shot commands: live-create, live-close).
  LiveLink(ClientSource& source, std::ostream& err, bool retry, BackOff back_off = {})
      : source_(source), err_(err), retry_(retry), back_off_(back_off) {}

  Result<client::CreateLiveResult> Create(const client::CreateLiveRequest& request);
  // The experiment's metadata (for its LiveState).
  Result<client::ExperimentMetadata> Metadata(const std::string& experiment);
  Result<client::AppendRowsResult> Append(const client::AppendRowsRequest& batch);
  Result<client::CloseLiveResult> Close(const std::string& experiment);

  const ClientSource& source() const { return source_; }

 private:
  // `call` on a connected client until it returns anything but kUnavailable.
  template <typename T>
  Result<T> Retrying(const std::function<Result<T>(client::Client&)>& call);
  void Wait(const Status& why);

  ClientSource& source_;
  std::ostream& err_;
  bool retry_;
  BackOff back_off_;
  std::chrono::milliseconds next_wait_{0};  // 0: the last call went through
};

}  // namespace ts::cli
