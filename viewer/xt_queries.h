// The analysis panels' questions to the server (issue 18): the smoke front along a line
// (Client::Front) and a point's history (Client::History), each on a background thread of its own
// (latest_asker.h), so that drawing never waits and a click's small history never waits behind a
// large front. Answers are shared, immutable: a front is megabytes, read every frame.
//
// Thread-safety: every method may be called from any thread.
// Failure: as LatestAsker's: the answer's Status.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "latest_asker.h"

namespace ts::viewer {

using FrontAnswer = AskedAnswer<client::FrontRequest, client::FrontResult>;
using HistoryAnswer = AskedAnswer<client::HistoryRequest, client::HistoryResult>;

class AnalysisWorker {
 public:
  AnalysisWorker(const std::string& host, std::uint16_t port, const client::TlsOptions& tls = {})
      : front_(host, port, tls, "tunnelsight-viewer front", &client::Client::Front),
        history_(host, port, tls, "tunnelsight-viewer history", &client::Client::History) {}

  // The serial the answer will carry.
  std::uint64_t AskFront(client::FrontRequest request) { return front_.Post(std::move(request)); }
  std::uint64_t AskHistory(client::HistoryRequest request) { return history_.Post(std::move(request)); }
  std::shared_ptr<const FrontAnswer> front() const { return front_.latest(); }
  std::shared_ptr<const HistoryAnswer> history() const { return history_.latest(); }
  // Waits until the answer with `serial` (or a later one) is there; null after `timeout`.
  std::shared_ptr<const FrontAnswer> WaitForFront(std::uint64_t serial, std::chrono::milliseconds timeout) const {
    return front_.WaitFor(serial, timeout);
  }
  std::shared_ptr<const HistoryAnswer> WaitForHistory(std::uint64_t serial, std::chrono::milliseconds timeout) const {
    return history_.WaitFor(serial, timeout);
  }

 private:
  LatestAsker<client::FrontRequest, client::FrontResult> front_;
  LatestAsker<client::HistoryRequest, client::HistoryResult> history_;
};

}  // namespace ts::viewer
