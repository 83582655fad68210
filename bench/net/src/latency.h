// Latency phases against a running server: seek-to-first-keyframe with the real SceneClient, and
// probe, visibility and dose with the real Client, each repeated and summarised as percentiles.
// Each call runs on the calling thread (plus the client library's reader thread) and returns when
// done; thread-safe (no shared state).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stream_load.h"
#include "ts/status.h"

namespace ts::bench {

struct LatencyStats {
  std::size_t samples = 0;
  double p50_ms = 0, p99_ms = 0, max_ms = 0;  // nearest-rank percentiles
  std::size_t failures = 0;                   // requests that failed or timed out (not in the samples)
  std::string first_failure;
};

// Nearest-rank p50 / p99 / max of `ms`.
LatencyStats Summarize(std::vector<double> ms, std::size_t failures = 0, std::string first_failure = {});

struct SeekOptions {
  int seeks = 200;
  std::uint32_t seed = 1;
  // A target at least this many keyframes from the previous one, so that the client never holds
  // it already (the server sends a keyframe once while it stays in the client's window).
  std::size_t min_jump = 16;
  std::chrono::milliseconds timeout{2'000};
};

// A SceneClient plays `scene` (its grid; lookahead the server's default, speed 1, looping) and
// seeks `options.seeks` times to random keyframe times; each sample is the time from sending the
// seek to the arrival of the keyframe at the target (the first of the new bracketing pair), as
// stamped by the client's reader thread when the frame's last byte was read.
Result<LatencyStats> MeasureSeekLatency(std::uint16_t port, const StreamScenario& scene, const SeekOptions& options);

struct QueryLatency {
  LatencyStats probe, visibility, dose;
  std::size_t probe_points = 0, probe_fields = 0;
  std::size_t dose_steps = 0;  // sub-steps of one walk, as the server cut it
  double route_m = 0, speed_m_s = 0;
};

// `each` probes (100 random points in the tunnel, six fields), exact visibility rays and doses
// along a 100 m route at 1.2 m/s, at random times of the record, one after another on one Client;
// one of each first, not counted, so that the field model is built.
Result<QueryLatency> MeasureQueryLatency(std::uint16_t port, const std::string& experiment, int each,
                                         std::uint32_t seed);

}  // namespace ts::bench
