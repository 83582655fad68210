// The viewer's questions to the server that are not keyframes: the visibility along a clicked
// direction, then the field values at the clicked point (ClickProbePoint: where the ray crosses
// the cross-section, else just short of where the sight line ended), and the dose along the
// camera's walk (with its band when the request asks for one). They run on one background thread with its own
// Client, so that drawing never waits for an answer; the render thread posts a request and reads
// the latest answer when it is there. A request posted while one of the same kind waits to start
// replaces it (only the newest click or walk matters).
//
// Thread-safety: every method may be called from any thread.
// Failure: a failed connect or query is the answer's Status; the connection is made again for the
// next request after a broken one.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "readout_text.h"
#include "ts/client/client.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::viewer {

// What a click asks besides the visibility: these fields at the clicked point (none: no probe).
struct ClickProbe {
  std::vector<std::string> fields;      // e.g. ClickProbeFields(with_errors)
  std::optional<SectionPlane> section;  // the cross-section shown, which a click can hit
};

struct VisibilityAnswer {
  std::uint64_t serial = 0;  // 1 for the first request, counting up
  client::VisibilityRequest request;
  Status status;             // OK: result holds the server's answer
  client::VisibilityResult result;
  // The probe at the clicked point, asked after a good visibility answer when fields were given.
  std::array<double, 3> probe_point_m{};
  Status probe_status;
  std::optional<client::ProbeResult> probe;
};

struct DoseAnswer {
  std::uint64_t serial = 0;
  std::size_t waypoints = 0;
  Status status;
  client::DoseTotals totals;
  std::optional<client::DoseCrossing> fed_1;
  std::optional<client::DoseBand> band;
};

class QueryWorker {
 public:
  QueryWorker(std::string host, std::uint16_t port, client::TlsOptions tls = {});
  ~QueryWorker();  // stops and joins the thread; a query in flight is finished first
  QueryWorker(const QueryWorker&) = delete;
  QueryWorker& operator=(const QueryWorker&) = delete;

  // Returns the serial the answer will carry. (Post takes mutex_ for the members these hand it,
  // which the analysis cannot see.)
  std::uint64_t AskVisibility(client::VisibilityRequest request, ClickProbe probe = {}) NO_THREAD_SAFETY_ANALYSIS;
  std::uint64_t AskDose(client::DoseRequest request) NO_THREAD_SAFETY_ANALYSIS;

  std::optional<VisibilityAnswer> visibility() const;
  std::optional<DoseAnswer> dose() const;
  // Whether a dose request waits or runs (the caller then does not post another).
  bool dose_pending() const;

  // Waits until the visibility answer with `serial` (or a later one) is there.
  std::optional<VisibilityAnswer> WaitForVisibility(std::uint64_t serial, std::chrono::milliseconds timeout) const;

 private:
  void Run();
  // Replaces what waits in `slot` and counts `serial` on, under mutex_; wakes the thread.
  template <typename Request>
  std::uint64_t Post(std::optional<Request>& slot, std::uint64_t& serial, Request request);
  Status EnsureConnected(std::unique_ptr<client::Client>& client) const;

  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;

  mutable ts::Mutex mutex_;
  mutable ts::CondVar changed_;
  std::optional<std::pair<client::VisibilityRequest, ClickProbe>> next_visibility_ GUARDED_BY(mutex_);
  std::optional<client::DoseRequest> next_dose_ GUARDED_BY(mutex_);
  std::uint64_t visibility_serial_ GUARDED_BY(mutex_) = 0, dose_serial_ GUARDED_BY(mutex_) = 0;  // of the newest request
  bool dose_running_ GUARDED_BY(mutex_) = false;
  std::optional<VisibilityAnswer> visibility_ GUARDED_BY(mutex_);
  std::optional<DoseAnswer> dose_ GUARDED_BY(mutex_);
  bool stop_ GUARDED_BY(mutex_) = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ts::viewer
