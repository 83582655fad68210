#include "ts/service/experiment_cache.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "linear_store_test.h"

namespace ts::service {
namespace {

using ExperimentCacheTest = testing::LinearStoreTest;

TEST_F(ExperimentCacheTest, ConcurrentFirstRequestsShareOneLoad) {
  ExperimentCache cache(*store_);
  std::vector<ExperimentCache::Entry> got(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) {
    threads.emplace_back([&, i] { got[i] = cache.Get("linear-tunnel").value(); });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.loads(), 1u);
  for (const auto& e : got) EXPECT_EQ(e.get(), got[0].get());
  EXPECT_EQ(got[0]->sensors.size(), 11u);
}

TEST_F(ExperimentCacheTest, AFailedLoadIsNotCached) {
  ExperimentCache cache(*store_);
  EXPECT_EQ(cache.Get("later").status().code(), StatusCode::kNotFound);
  ASSERT_TRUE(store_->Import(testing::LinearExperiment("later")).ok());
  auto entry = cache.Get("later");
  ASSERT_TRUE(entry.ok());
  EXPECT_EQ((*entry)->info.name, "later");
  EXPECT_EQ(cache.loads(), 2u);
}

}  // namespace
}  // namespace ts::service
