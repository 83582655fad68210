#include "ts/service/experiment_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <thread>
#include <vector>

#include "test_experiment.h"

namespace ts::service {
namespace {

namespace fs = std::filesystem;

class ExperimentCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ts-cache-test-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto store = store::ExperimentStore::Open(dir_ / "experiments.db");
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
    ASSERT_TRUE(store_->Import(testing::LinearExperiment()).ok());
  }
  void TearDown() override {
    store_.reset();
    fs::remove_all(dir_);
  }
  fs::path dir_;
  std::unique_ptr<store::ExperimentStore> store_;
};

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
