// The difference section's questions to the server (Client::Difference) on a background thread
// (latest_asker.h): only the newest plane and time matter.
//
// Thread-safety: every method may be called from any thread.
// Failure: as LatestAsker's: the answer's Status.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "latest_asker.h"

namespace ts::viewer {

using DifferenceAnswer = AskedAnswer<client::DifferenceRequest, client::DifferenceResult>;

class DifferenceWorker {
 public:
  DifferenceWorker(std::string host, std::uint16_t port, client::TlsOptions tls = {})
      : asker_(std::move(host), port, std::move(tls), "tunnelsight-viewer difference", &client::Client::Difference) {}

  // Returns the serial the answer will carry.
  std::uint64_t Ask(client::DifferenceRequest request) { return asker_.Post(std::move(request)); }
  std::optional<DifferenceAnswer> answer() const { return Copy(asker_.latest()); }
  // Waits until the answer with `serial` (or a later one) is there.
  std::optional<DifferenceAnswer> WaitFor(std::uint64_t serial, std::chrono::milliseconds timeout) const {
    return Copy(asker_.WaitFor(serial, timeout));
  }

 private:
  static std::optional<DifferenceAnswer> Copy(const std::shared_ptr<const DifferenceAnswer>& a) {
    return a ? std::optional<DifferenceAnswer>(*a) : std::nullopt;
  }
  LatestAsker<client::DifferenceRequest, client::DifferenceResult> asker_;
};

}  // namespace ts::viewer
