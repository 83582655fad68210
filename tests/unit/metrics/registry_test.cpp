// The request registry: counts by kind and outcome, histograms by kind, exact under threads, bounded.
#include "ts/metrics/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

namespace ts::metrics {
namespace {

TEST(RegistryTest, CountsRequestsByKindAndOutcome) {
  Registry r;
  r.Observe("list_experiments", "ok", 1.5);
  r.Observe("list_experiments", "ok", 0.25);
  r.Observe("get_metadata", "not_found", 3);
  const std::vector<RequestCount> want = {{"get_metadata", "not_found", 1, 3.0}, {"list_experiments", "ok", 2, 1.75}};
  EXPECT_EQ(r.Requests(), want);
}

TEST(RegistryTest, HistogramBucketsIncludeTheirUpperBound) {
  Registry r;
  r.Observe("dose", "ok", 0.5);           // le 0.5 ms
  r.Observe("dose", "ok", 0.5001);        // le 1 ms
  r.Observe("dose", "not_found", 10000);  // le 10 s, another outcome of the same kind
  r.Observe("dose", "ok", 10000.001);     // +Inf
  r.Observe("dose", "ok", -1);            // counted as 0 ms
  const auto latencies = r.Latencies();
  ASSERT_EQ(latencies.size(), 1u);
  const LatencyHistogram& h = latencies[0];
  EXPECT_EQ(h.kind, "dose");
  EXPECT_EQ(h.count, 5u);
  EXPECT_EQ(h.buckets[0], 2u);
  EXPECT_EQ(h.buckets[1], 1u);
  EXPECT_EQ(h.buckets[kLatencyBuckets - 2], 1u);
  EXPECT_EQ(h.buckets[kLatencyBuckets - 1], 1u);
  EXPECT_DOUBLE_EQ(h.sum_ms, 0.5 + 0.5001 + 10000 + 10000.001);
}

TEST(RegistryTest, ThreadsObservingAtOnceLoseNoCount) {
  Registry r;
  constexpr int kThreads = 4, kEach = 20000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&r, t] {
      const std::string mine = "kind_" + std::to_string(t);
      for (int i = 0; i < kEach; ++i) {
        r.Observe("shared", i % 2 == 0 ? "ok" : "not_found", 1);  // every thread makes these pairs
        r.Observe(mine, "ok", 2);
      }
    });
  }
  for (auto& t : threads) t.join();
  const auto requests = r.Requests();
  ASSERT_EQ(requests.size(), 2u + kThreads);
  for (const RequestCount& c : requests) {
    const std::uint64_t want = c.kind == "shared" ? kThreads * kEach / 2 : kEach;
    EXPECT_EQ(c.count, want) << c.kind << " " << c.outcome;
    EXPECT_DOUBLE_EQ(c.total_ms, static_cast<double>(want) * (c.kind == "shared" ? 1 : 2)) << c.kind;
  }
  for (const LatencyHistogram& h : r.Latencies()) {
    EXPECT_EQ(h.count, h.kind == "shared" ? std::uint64_t{kThreads * kEach} : std::uint64_t{kEach}) << h.kind;
  }
}

TEST(RegistryTest, NamesThatAreNotPlainAreFoldedSoClientsCannotGrowIt) {
  Registry r;
  r.Observe("tls", "tlsv1 alert unknown ca", 0);  // a TLS error's text as the outcome
  r.Observe("Bad\nKind", "ok", 0);
  const std::vector<RequestCount> want = {{"other", "ok", 1, 0}, {"tls", "error", 1, 0}};
  EXPECT_EQ(r.Requests(), want);
}

TEST(RegistryTest, PairsBeyondTheLimitAreCountedAsOther) {
  Registry r;
  for (std::size_t i = 0; i < Registry::kMaxSeries + 10; ++i) r.Observe("k" + std::to_string(i), "ok", 1);
  const auto requests = r.Requests();
  ASSERT_EQ(requests.size(), Registry::kMaxSeries + 1);
  std::uint64_t total = 0;
  for (const RequestCount& c : requests) total += c.count;
  EXPECT_EQ(total, Registry::kMaxSeries + 10);
  const auto other =
      std::find_if(requests.begin(), requests.end(), [](const RequestCount& c) { return c.kind == "other"; });
  ASSERT_NE(other, requests.end());
  EXPECT_EQ(other->outcome, "other");
  EXPECT_EQ(other->count, 10u);
}

}  // namespace
}  // namespace ts::metrics
