// What the server reports about itself at one moment: ServerStatusReply (the `tunnelsight status`
// command) and the Prometheus text (Server::MetricsText) are both made from one Snapshot, so they
// agree. The service fills what it knows (ts::service::Service::StatusSnapshot), the stream server
// its counters (StreamFacts). Plain values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ts/metrics/registry.h"

namespace ts::metrics {

// The streaming side's counters (ts::stream::StreamServer::facts()).
struct StreamFacts {
  std::uint64_t scenes = 0;               // open now
  std::uint64_t sessions = 0;             // shared sessions alive
  std::uint64_t keyframes_sent = 0;       // since start
  std::uint64_t frames_computed = 0;      // field frames computed since start (the cache's misses)
  std::uint64_t frame_cache_bytes = 0;    // held now (values and encodings)
  std::uint64_t frame_cache_lookups = 0;  // field frames asked of the cache since start
};

struct Snapshot {
  std::string version;  // "tunnelsight-server/0.1.0"
  double uptime_s = 0;
  std::optional<std::uint64_t> connections;  // open now; unset where nobody counts them (in-process)
  std::uint64_t experiments = 0;             // stored
  std::uint64_t live_experiments = 0;        // of which being recorded
  std::uint64_t requests_served = 0;         // requests the service answered since start
  std::uint64_t resident_bytes = 0;          // the process's resident memory; 0 when unknown
  StreamFacts stream;
  std::vector<RequestCount> requests;       // Registry::Requests()
  std::vector<LatencyHistogram> latencies;  // Registry::Latencies()
};

}  // namespace ts::metrics
