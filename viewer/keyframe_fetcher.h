// Fetches keyframes from the server on a background thread, so that rendering never waits for
// the network. The render thread says which keyframe times it wants (Want) and picks up those
// that have arrived (Get); frames no longer wanted are dropped.
//
// Thread-safety: every method may be called from any thread. The fetch thread owns its own
// Client (one per thread), connected lazily and replaced after a broken connection.
// Failure: a failed fetch is kept as last_error() and retried after a pause.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ts/client/client.h"
#include "ts/render/temperature_grid.h"
#include "ts/status.h"

namespace ts::viewer {

class KeyframeFetcher {
 public:
  // Starts the fetch thread; nothing is fetched until Want. REQUIRES: `metadata` describes an
  // experiment the server at host:port holds.
  KeyframeFetcher(std::string host, std::uint16_t port, client::ExperimentMetadata metadata);
  ~KeyframeFetcher();  // stops and joins the fetch thread
  KeyframeFetcher(const KeyframeFetcher&) = delete;
  KeyframeFetcher& operator=(const KeyframeFetcher&) = delete;

  // Replaces the wanted keyframe times, most urgent first. Cheap when nothing changed.
  void Want(std::vector<double> times_s);
  // The keyframe at `time_s` if it has arrived.
  std::shared_ptr<const render::TemperatureGrid> Get(double time_s) const;
  // Waits until every keyframe of `times_s` has arrived (after Want-ing them). On timeout or a
  // failed fetch: the error.
  Status WaitFor(const std::vector<double>& times_s, std::chrono::milliseconds timeout);
  // The last fetch error, "" once a later fetch succeeded.
  std::string last_error() const;

 private:
  void Run();
  // The first wanted time not yet fetched, under mutex_.
  bool NextMissing(double* time_s) const;

  const std::string host_;
  const std::uint16_t port_;
  const client::ExperimentMetadata metadata_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;  // wanted_, frames_ or stop_ changed
  std::vector<double> wanted_;
  std::map<double, std::shared_ptr<const render::TemperatureGrid>> frames_;
  std::string last_error_;
  std::uint64_t failures_ = 0;  // counts failed fetches, so waiters notice a new one
  bool stop_ = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ts::viewer
