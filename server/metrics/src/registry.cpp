#include "ts/metrics/registry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <utility>

namespace ts::metrics {

struct Registry::Series {
  Series(std::string k, std::string o) : kind(std::move(k)), outcome(std::move(o)) {}
  const std::string kind, outcome;
  std::atomic<std::uint64_t> count{0};
  std::atomic<std::uint64_t> total_ns{0};
  std::array<std::atomic<std::uint64_t>, kLatencyBuckets> buckets{};
};

namespace {

constexpr std::string_view kOther = "other";

bool PlainName(std::string_view s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::size_t HashOf(std::string_view kind, std::string_view outcome) {
  const std::hash<std::string_view> h;
  return h(kind) * 0x9e3779b97f4a7c15ULL ^ h(outcome);
}

std::uint64_t Nanoseconds(double ms) {
  if (!(ms > 0)) return 0;  // negative or NaN
  const double ns = std::round(ms * 1e6);
  return ns >= 1.8e19 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(ns);
}

// kLatencyBoundsMs in nanoseconds: the bucket test is exact on integers.
const std::array<std::uint64_t, kLatencyBoundsMs.size()>& BoundsNs() {
  static const auto kBounds = [] {
    std::array<std::uint64_t, kLatencyBoundsMs.size()> b{};
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = Nanoseconds(kLatencyBoundsMs[i]);
    return b;
  }();
  return kBounds;
}

std::size_t BucketOf(std::uint64_t ns) {
  const auto& bounds = BoundsNs();
  return static_cast<std::size_t>(std::lower_bound(bounds.begin(), bounds.end(), ns) - bounds.begin());
}

double Milliseconds(std::uint64_t ns) { return static_cast<double>(ns) / 1e6; }

}  // namespace

Registry::Registry() = default;
Registry::~Registry() = default;

Registry::Series* Registry::Find(std::string_view kind, std::string_view outcome, std::size_t hash) const {
  for (std::size_t i = 0; i < kSlots; ++i) {
    Series* s = slots_[(hash + i) & (kSlots - 1)].load(std::memory_order_acquire);
    if (s == nullptr) return nullptr;
    if (s->kind == kind && s->outcome == outcome) return s;
  }
  return nullptr;
}

Registry::Series* Registry::Insert(std::string_view kind, std::string_view outcome, std::size_t hash) {
  ts::MutexLock lock(mu_);
  // Another thread may have made it meanwhile; only this one (under mu_) fills empty slots.
  if (Series* s = Find(kind, outcome, hash)) return s;
  if (owned_.size() >= kMaxSeries && !(kind == kOther && outcome == kOther)) {
    lock.unlock();
    const std::size_t other = HashOf(kOther, kOther);
    if (Series* s = Find(kOther, kOther, other)) return s;
    return Insert(kOther, kOther, other);
  }
  auto series = std::make_unique<Series>(std::string(kind), std::string(outcome));
  for (std::size_t i = 0;; ++i) {  // kSlots > kMaxSeries + 1: an empty slot is always found
    auto& slot = slots_[(hash + i) & (kSlots - 1)];
    if (slot.load(std::memory_order_relaxed) == nullptr) {
      slot.store(series.get(), std::memory_order_release);
      break;
    }
  }
  owned_.push_back(std::move(series));
  return owned_.back().get();
}

void Registry::Observe(std::string_view kind, std::string_view outcome, double duration_ms) {
  if (!PlainName(kind)) kind = kOther;
  if (!PlainName(outcome)) outcome = "error";
  const std::size_t hash = HashOf(kind, outcome);
  Series* s = Find(kind, outcome, hash);
  if (s == nullptr) s = Insert(kind, outcome, hash);
  const std::uint64_t ns = Nanoseconds(duration_ms);
  s->count.fetch_add(1, std::memory_order_relaxed);
  s->total_ns.fetch_add(ns, std::memory_order_relaxed);
  s->buckets[BucketOf(ns)].fetch_add(1, std::memory_order_relaxed);
}

std::vector<RequestCount> Registry::Requests() const {
  std::vector<RequestCount> out;
  for (const auto& slot : slots_) {
    const Series* s = slot.load(std::memory_order_acquire);
    if (s == nullptr) continue;
    out.push_back({s->kind, s->outcome, s->count.load(std::memory_order_relaxed),
                   Milliseconds(s->total_ns.load(std::memory_order_relaxed))});
  }
  std::sort(out.begin(), out.end(), [](const RequestCount& a, const RequestCount& b) {
    return std::tie(a.kind, a.outcome) < std::tie(b.kind, b.outcome);
  });
  return out;
}

std::vector<LatencyHistogram> Registry::Latencies() const {
  // Summed in nanoseconds per kind, then converted once: the sum does not depend on slot order.
  struct Sum {
    std::array<std::uint64_t, kLatencyBuckets> buckets{};
    std::uint64_t count = 0, ns = 0;
  };
  std::map<std::string_view, Sum> by_kind;
  for (const auto& slot : slots_) {
    const Series* s = slot.load(std::memory_order_acquire);
    if (s == nullptr) continue;
    Sum& sum = by_kind[s->kind];
    for (std::size_t i = 0; i < kLatencyBuckets; ++i) {
      const std::uint64_t n = s->buckets[i].load(std::memory_order_relaxed);
      sum.buckets[i] += n;
      sum.count += n;  // from the buckets, so that the +Inf bucket always equals _count
    }
    sum.ns += s->total_ns.load(std::memory_order_relaxed);
  }
  std::vector<LatencyHistogram> out;
  out.reserve(by_kind.size());
  for (const auto& [kind, sum] : by_kind)
    out.push_back({std::string(kind), sum.buckets, sum.count, Milliseconds(sum.ns)});
  return out;
}

}  // namespace ts::metrics
