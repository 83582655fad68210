// The request registry: how many requests of each kind ended with each outcome, how long they took
// in all, and per kind a latency histogram with Prometheus' cumulative buckets (kLatencyBoundsMs).
// The network layer feeds it every request it answers (net::SessionOptions::observe, one call per
// request log entry); ServerStatusReply.requests and the Prometheus text read it.
//
// Lock-light: Observe finds its series in a fixed open-addressed table of atomic pointers without a
// lock and adds to atomics; only the first request of a new (kind, outcome) pair takes the mutex,
// to make its series. Series are never freed before the registry.
// Bounded: a kind or outcome that is not a plain name ([a-z0-9_]+, as the request log's kinds and
// error code names are) is counted as "other" ("error" for an outcome), and once kMaxSeries pairs
// exist further new pairs are counted under ("other", "other"): no client can grow it without bound.
// Durations are kept in whole nanoseconds (sums are exact and deterministic); a negative or NaN
// duration counts as 0.
//
// Thread-safety: every method may be called from any thread at once. Readers see each counter's
// value at some instant during the call (a snapshot is not one atomic cut across series).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ts/mutex.h"

namespace ts::metrics {

// The latency buckets' upper bounds, ms (inclusive, as Prometheus' `le`); a last bucket, +Inf, holds
// the rest.
inline constexpr std::array<double, 14> kLatencyBoundsMs = {0.5, 1,   2.5, 5,    10,   25,   50,
                                                            100, 250, 500, 1000, 2500, 5000, 10000};
inline constexpr std::size_t kLatencyBuckets = kLatencyBoundsMs.size() + 1;

// How many requests of one kind ended with one outcome (ServerStatusReply.requests).
struct RequestCount {
  std::string kind;     // "get_frame", "hello", ...
  std::string outcome;  // "ok" or an error code name ("not_found", ...)
  std::uint64_t count = 0;
  double total_ms = 0;  // the sum of their durations
  bool operator==(const RequestCount&) const = default;
};

// The durations of one kind's requests, every outcome together.
struct LatencyHistogram {
  std::string kind;
  // buckets[i]: requests of at most kLatencyBoundsMs[i] ms and more than the bound before (not
  // cumulative); the last: more than the largest bound.
  std::array<std::uint64_t, kLatencyBuckets> buckets{};
  std::uint64_t count = 0;
  double sum_ms = 0;
  bool operator==(const LatencyHistogram&) const = default;
};

class Registry {
 public:
  // Distinct (kind, outcome) pairs kept, at most; ("other", "other") takes the rest.
  static constexpr std::size_t kMaxSeries = 256;

  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  void Observe(std::string_view kind, std::string_view outcome, double duration_ms);

  // Every pair seen so far, sorted by kind then outcome.
  std::vector<RequestCount> Requests() const;
  // One histogram per kind seen so far, sorted by kind.
  std::vector<LatencyHistogram> Latencies() const;

 private:
  struct Series;
  static constexpr std::size_t kSlots = 1024;  // a power of two, four times kMaxSeries and more

  Series* Find(std::string_view kind, std::string_view outcome, std::size_t hash) const;
  Series* Insert(std::string_view kind, std::string_view outcome, std::size_t hash);

  std::array<std::atomic<Series*>, kSlots> slots_{};
  ts::Mutex mu_;  // making a series
  std::vector<std::unique_ptr<Series>> owned_ GUARDED_BY(mu_);
};

}  // namespace ts::metrics
