#include "ts/stream/frame_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <future>
#include <thread>

#include "sample_experiment.h"
#include "ts/net/asio.h"

namespace ts::stream {
namespace {

class FrameCacheTest : public ::testing::Test {
 public:
  FrameCache::Request RequestAt(double time_s) const { return Request(time_s); }

 protected:
  FrameCacheTest() {
    auto model = models_.Get(testing::SampleExperiment(), core::InterpolationMethod::kPile);
    EXPECT_TRUE(model.ok()) << model.status().ToString();
    if (model.ok()) model_ = std::move(model).value();
  }
  ~FrameCacheTest() override { pool_.join(); }  // no task may outlive the cache

  FrameCache::Request Request(double time_s, Encoding encoding = Encoding::kFloat32) const {
    return {model_, {core::Field::kTemperature, core::Field::kCo},
            false,  core::GridSpec::Spanning({0, -4, 0}, {850, 4, 7.5}, 40, 4, 6),
            time_s, encoding};
  }
  FrameCache::Records Get(FrameCache& cache, const FrameCache::Request& request) {
    std::promise<Result<FrameCache::Records>> got;
    cache.Get(request, [&](Result<FrameCache::Records> r) { got.set_value(std::move(r)); });
    auto records = got.get_future().get();
    EXPECT_TRUE(records.ok()) << records.status().ToString();
    return records.ok() ? std::move(records).value() : FrameCache::Records{};
  }
  static v1::EncodedField Parse(const std::string& record) {
    v1::Keyframe k;  // a record is a Keyframe.fields entry, tag and length included
    EXPECT_TRUE(k.ParseFromString(record));
    return k.fields_size() == 1 ? k.fields(0) : v1::EncodedField{};
  }
  static std::vector<float> Floats(const v1::EncodedField& f) {
    std::vector<float> out(f.values().size() / 4);
    std::memcpy(out.data(), f.values().data(), out.size() * 4);
    return out;
  }

  service::FieldModelCache models_;
  service::FieldModelCache::Entry model_;
  boost::asio::thread_pool pool_{4};
  FrameCache::Post post_ = [this](std::function<void()> task) { boost::asio::post(pool_, std::move(task)); };
};

TEST_F(FrameCacheTest, ManyAskingAtOnceComputeEachFieldOnce) {
  FrameCache cache(post_, std::size_t{64} << 20);
  std::vector<FrameCache::Records> got(16);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = Get(cache, Request(600)); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.computed(), 2u);
  for (const auto& r : got) {
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].get(), got[0][0].get());  // one encoding shared by all
    EXPECT_EQ(r[1].get(), got[0][1].get());
  }
}

TEST_F(FrameCacheTest, EachEncodingIsMadeOnceFromTheSameValues) {
  FrameCache cache(post_, std::size_t{64} << 20);
  const auto f32 = Get(cache, Request(600));
  const auto q16 = Get(cache, Request(600, Encoding::kQuant16));
  const auto again = Get(cache, Request(600, Encoding::kQuant16));
  EXPECT_EQ(cache.computed(), 2u);
  EXPECT_NE(f32[0].get(), q16[0].get());
  EXPECT_EQ(q16[0].get(), again[0].get());
}

TEST_F(FrameCacheTest, EveryKeyframeTimeIsItsOwnFrame) {
  FrameCache cache(post_, std::size_t{64} << 20);
  Get(cache, Request(600));
  Get(cache, Request(1200));
  EXPECT_EQ(cache.computed(), 4u);
  EXPECT_EQ(cache.entries(), 4u);
}

TEST_F(FrameCacheTest, Float32RecordsHoldTheFieldModelsValues) {
  FrameCache cache(post_, std::size_t{64} << 20);
  const auto request = Request(600);
  const auto records = Get(cache, request);
  const std::vector<core::Field> fields{core::Field::kTemperature, core::Field::kCo};
  auto expected = model_->model.OnGrid(600, fields, request.grid);
  ASSERT_TRUE(expected.ok());
  const v1::EncodedField temperature = Parse(*records[0]);
  EXPECT_EQ(temperature.name(), "temperature");
  EXPECT_EQ(temperature.unit(), "C");
  EXPECT_EQ(Floats(temperature), expected->fields[0].values);
  const v1::EncodedField co = Parse(*records[1]);
  EXPECT_EQ(co.name(), "co");
  EXPECT_EQ(Floats(co), expected->fields[1].values);
}

TEST_F(FrameCacheTest, QuantizedValuesAreWithinTheirStatedError) {
  FrameCache cache(post_, std::size_t{64} << 20);
  const std::vector<float> exact = Floats(Parse(*Get(cache, Request(900))[0]));
  for (Encoding e : {Encoding::kQuant16, Encoding::kQuant8}) {
    const v1::EncodedField q = Parse(*Get(cache, Request(900, e))[0]);
    const bool wide = e == Encoding::kQuant16;
    ASSERT_EQ(q.values().size(), exact.size() * (wide ? 2 : 1));
    EXPECT_GT(q.max_abs_error(), 0);
    const auto* codes = reinterpret_cast<const unsigned char*>(q.values().data());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      const unsigned code = wide ? codes[2 * i] | (codes[2 * i + 1] << 8) : codes[i];
      const double decoded = static_cast<double>(q.offset()) + code * static_cast<double>(q.scale());
      ASSERT_LE(std::fabs(decoded - exact[i]), q.max_abs_error()) << "point " << i;
    }
  }
}

TEST_F(FrameCacheTest, NearestSensorDistanceComesLast) {
  FrameCache cache(post_, std::size_t{64} << 20);
  auto request = Request(600);
  request.nearest_sensor = true;
  const auto records = Get(cache, request);
  ASSERT_EQ(records.size(), 3u);
  const v1::EncodedField nearest = Parse(*records[2]);
  EXPECT_EQ(nearest.name(), "nearest_sensor_m");
  EXPECT_EQ(nearest.unit(), "m");
  for (float d : Floats(nearest)) EXPECT_GE(d, 0);
}

TEST_F(FrameCacheTest, ItStaysWithinItsBytesDroppingTheLeastRecentlyUsed) {
  // One frame here is 2 fields x 960 points x 4 bytes of values plus their records: about 15 KiB.
  FrameCache cache(post_, 40'000);
  Get(cache, Request(0));
  Get(cache, Request(600));
  Get(cache, Request(0));  // now the most recent
  Get(cache, Request(1200));
  EXPECT_LE(cache.bytes(), 40'000u);
  const std::uint64_t before = cache.computed();
  Get(cache, Request(0));
  EXPECT_EQ(cache.computed(), before);  // still cached
  Get(cache, Request(600));
  EXPECT_GT(cache.computed(), before);  // was evicted
}

TEST_F(FrameCacheTest, ForgetDropsAnExperimentsFrames) {
  FrameCache cache(post_, std::size_t{64} << 20);
  Get(cache, Request(600));
  cache.Forget("memorial-615b");
  EXPECT_EQ(cache.entries(), 0u);
  EXPECT_EQ(cache.bytes(), 0u);
  Get(cache, Request(600));
  EXPECT_EQ(cache.computed(), 4u);
}

TEST_F(FrameCacheTest, PrefetchComputesWithoutAnswering) {
  FrameCache cache(post_, std::size_t{64} << 20);
  cache.Prefetch(Request(600));
  Get(cache, Request(600));
  EXPECT_EQ(cache.computed(), 2u);
}

// A worker that runs only when told: which of the booked computations runs first shows.
class ManualWorker {
 public:
  FrameCache::Post Post() {
    return [this](std::function<void()> task) { tasks_.push_back(std::move(task)); };
  }
  void RunFirst() { Run(tasks_.begin()); }
  void RunLast() { Run(std::prev(tasks_.end())); }
  std::size_t waiting() const { return tasks_.size(); }

 private:
  void Run(std::vector<std::function<void()>>::iterator it) {
    ASSERT_FALSE(tasks_.empty());
    auto task = std::move(*it);
    tasks_.erase(it);
    task();
  }
  std::vector<std::function<void()>> tasks_;
};

// Two prefetches booked (600 s, 610 s), nothing run yet; then a Get of `time_s`.
struct TwoPrefetchesThenAGet {
  TwoPrefetchesThenAGet(FrameCacheTest& test, double time_s) {
    cache.Prefetch(test.RequestAt(600));
    cache.Prefetch(test.RequestAt(610));
    cache.Get(test.RequestAt(time_s), [this](Result<FrameCache::Records> r) { answered = r.ok(); });
  }
  ManualWorker worker;
  FrameCache cache{worker.Post(), std::size_t{64} << 20};
  bool answered = false;
};

TEST_F(FrameCacheTest, WhatAGetWaitsForIsComputedBeforeEarlierPrefetches) {
  TwoPrefetchesThenAGet s(*this, 620);
  s.worker.RunFirst();  // the first computation to run is the Get's
  EXPECT_EQ(s.cache.computed(), 2u);
  s.worker.RunLast();  // its encoding, booked by that computation
  EXPECT_TRUE(s.answered);
  while (s.worker.waiting() > 0) s.worker.RunFirst();  // the prefetches still run
  EXPECT_EQ(s.cache.computed(), 6u);
}

TEST_F(FrameCacheTest, AGetForAPrefetchedFrameMovesItsComputationUp) {
  TwoPrefetchesThenAGet s(*this, 610);
  EXPECT_EQ(s.worker.waiting(), 2u);  // no second computation of 610
  s.worker.RunFirst();
  s.worker.RunLast();
  EXPECT_TRUE(s.answered);
  EXPECT_EQ(s.cache.computed(), 2u);
  s.worker.RunFirst();
  EXPECT_EQ(s.cache.computed(), 4u);
}

// A live experiment's copies follow one another: what was being computed for the old copy when it
// was forgotten is answered but not kept, and guesses for it are not computed at all.
TEST_F(FrameCacheTest, AFrameComputedAcrossAForgetIsAnsweredButNotKept) {
  ManualWorker worker;
  FrameCache cache(worker.Post(), std::size_t{64} << 20);
  bool answered = false;
  cache.Get(RequestAt(600), [&](Result<FrameCache::Records> r) { answered = r.ok(); });
  cache.Forget("memorial-615b");
  while (worker.waiting() > 0) worker.RunFirst();
  EXPECT_TRUE(answered);
  EXPECT_EQ(cache.entries(), 0u);
  EXPECT_EQ(cache.bytes(), 0u);
}

TEST_F(FrameCacheTest, AGuessAtAForgottenCopyIsNotComputed) {
  ManualWorker worker;
  FrameCache cache(worker.Post(), std::size_t{64} << 20);
  cache.Prefetch(RequestAt(600));
  cache.Forget("memorial-615b");
  while (worker.waiting() > 0) worker.RunFirst();
  EXPECT_EQ(cache.computed(), 0u);
  EXPECT_EQ(cache.entries(), 0u);
  bool answered = false;  // and the frame can be asked for again
  cache.Get(RequestAt(600), [&](Result<FrameCache::Records> r) { answered = r.ok(); });
  while (worker.waiting() > 0) worker.RunFirst();
  EXPECT_TRUE(answered);
  EXPECT_EQ(cache.computed(), 2u);
}

TEST_F(FrameCacheTest, LookupsCountEveryFieldAskedSoHitsAreLookupsLessComputed) {
  FrameCache cache(post_, std::size_t{64} << 20);
  Get(cache, Request(600));                               // two fields computed
  Get(cache, Request(600));                               // two hits
  EXPECT_TRUE(cache.TryGet(Request(600)).has_value());    // two more
  EXPECT_FALSE(cache.TryGet(Request(1200)).has_value());  // not found: a Get follows, which counts
  EXPECT_EQ(cache.lookups(), 6u);
  EXPECT_EQ(cache.computed(), 2u);
  EXPECT_GT(cache.bytes(), 0u);
}

}  // namespace
}  // namespace ts::stream
