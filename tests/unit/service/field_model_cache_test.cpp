#include "ts/service/field_model_cache.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "linear_store_test.h"

namespace ts::service {
namespace {

using core::InterpolationMethod;

class FieldModelCacheTest : public testing::LinearStoreTest {
 protected:
  ExperimentCache::Entry Loaded(const std::string& name = "linear-tunnel") {
    return std::make_shared<const core::Experiment>(store_->Load(name).value());
  }
  FieldModelCache cache_;
};

TEST_F(FieldModelCacheTest, ConcurrentFirstRequestsShareOneBuild) {
  const auto experiment = Loaded();
  std::vector<FieldModelCache::Entry> got(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) {
    threads.emplace_back([&, i] { got[i] = cache_.Get(experiment, InterpolationMethod::kRbf).value(); });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache_.builds(), 1u);
  for (const auto& e : got) EXPECT_EQ(e.get(), got[0].get());
  EXPECT_EQ(&got[0]->model.experiment(), experiment.get());
}

TEST_F(FieldModelCacheTest, EachMethodHasItsOwnModel) {
  const auto experiment = Loaded();
  auto pile = cache_.Get(experiment, InterpolationMethod::kPile);
  auto idw = cache_.Get(experiment, InterpolationMethod::kIdw);
  ASSERT_TRUE(pile.ok() && idw.ok());
  EXPECT_NE(pile->get(), idw->get());
  EXPECT_EQ(cache_.Get(experiment, InterpolationMethod::kPile)->get(), pile->get());
  EXPECT_EQ(cache_.builds(), 2u);
}

TEST_F(FieldModelCacheTest, AModelKeepsItsExperimentAlive) {
  auto experiment = Loaded();
  const core::Experiment* raw = experiment.get();
  auto model = cache_.Get(experiment, InterpolationMethod::kPile).value();
  experiment.reset();
  EXPECT_EQ(&model->model.experiment(), raw);
  EXPECT_EQ(model->model.experiment().sensors.size(), 11u);
}

TEST_F(FieldModelCacheTest, AnotherCopyOfTheExperimentGetsANewModel) {
  auto first = cache_.Get(Loaded(), InterpolationMethod::kPile).value();
  const auto reloaded = Loaded();
  auto second = cache_.Get(reloaded, InterpolationMethod::kPile).value();
  EXPECT_NE(first.get(), second.get());
  EXPECT_EQ(&second->model.experiment(), reloaded.get());
  EXPECT_EQ(cache_.size(), 1u);
}

TEST_F(FieldModelCacheTest, AFailedBuildIsNotCached) {
  core::Experiment bad = testing::LinearExperiment("bad-derivation");
  bad.info.derivation["specific_heat_kj_kg_k"] = -1;
  auto experiment = std::make_shared<const core::Experiment>(bad);
  EXPECT_FALSE(cache_.Get(experiment, InterpolationMethod::kPile).ok());
  EXPECT_EQ(cache_.size(), 0u);
  EXPECT_EQ(cache_.builds(), 1u);
}

}  // namespace
}  // namespace ts::service
