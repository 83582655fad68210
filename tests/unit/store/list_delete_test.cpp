#include <chrono>
#include <string>

#include "store_test_support.h"

namespace ts::store {
namespace {

using testing::MakeExperiment;
using testing::QueryText;

class ListDeleteTest : public testing::StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
  }
  static std::int64_t Now() {
    return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  std::string Count(const std::string& table) const {
    return QueryText(db_file(), "SELECT COUNT(*) FROM " + table);
  }

  std::unique_ptr<ExperimentStore> store_;
};

TEST_F(ListDeleteTest, EmptyStoreListsNothing) {
  auto list = store_->List();
  ASSERT_TRUE(list.ok());
  EXPECT_TRUE(list->empty());
}

TEST_F(ListDeleteTest, ListIsOrderedByNameWithSummaryFields) {
  const std::int64_t before = Now();
  for (const char* name : {"zeta", "alpha", "mid-2", "mid-10"})
    ASSERT_TRUE(store_->Import(MakeExperiment(name, 4, 9)).ok());
  core::Experiment full = MakeExperiment("beta", 3, 2);
  full.info.scale = "full";
  full.info.scale_factor = 1.0;
  ASSERT_TRUE(store_->Import(full).ok());

  auto list = store_->List();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->size(), 5u);
  const char* order[] = {"alpha", "beta", "mid-10", "mid-2", "zeta"};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ((*list)[i].name, order[i]);
  const ExperimentSummary& alpha = (*list)[0];
  EXPECT_EQ(alpha.title, MakeExperiment("alpha").info.title);
  EXPECT_EQ(alpha.scale, "model");
  EXPECT_EQ((*list)[1].scale, "full");
  EXPECT_EQ(alpha.sensor_count, 4);
  EXPECT_EQ((*list)[1].sensor_count, 3);
  EXPECT_GE(alpha.imported_at_unix_s, before);
  EXPECT_LE(alpha.imported_at_unix_s, Now());
}

TEST_F(ListDeleteTest, TimeSpanCoversEverySensorButNoSignal) {
  core::Experiment e = MakeExperiment("span", 3, 4);
  e.sensors[1].series.times_s = {-2.0, 0.0, 1.0, 3.0};
  e.sensors[2].series.times_s = {0.0, 5.0, 40.0, 41.5};
  e.signals[0].series = {{-100.0, 100.0}, {1.0f, 2.0f}};
  ASSERT_TRUE(store_->Import(e).ok());
  auto list = store_->List();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ(list->front().start_time_s, -2.0);
  EXPECT_EQ(list->front().end_time_s, 41.5);
}

TEST_F(ListDeleteTest, DeleteRemovesEveryRowOfTheExperiment) {
  ASSERT_TRUE(store_->Import(MakeExperiment("gone", 8, 10)).ok());
  ASSERT_EQ(Count("sensors"), "8");
  ASSERT_TRUE(store_->Delete("gone").ok());
  for (const char* table : {"experiments", "ranges", "derivation", "timebases", "sensors", "signals"})
    EXPECT_EQ(Count(table), "0") << table;
  EXPECT_EQ(store_->Load("gone").status().code(), StatusCode::kNotFound);
}

TEST_F(ListDeleteTest, DeleteLeavesOtherExperimentsWhole) {
  ASSERT_TRUE(store_->Import(MakeExperiment("first", 5, 6)).ok());
  ASSERT_TRUE(store_->Import(MakeExperiment("second", 7, 6)).ok());
  ASSERT_TRUE(store_->Delete("first").ok());
  EXPECT_EQ(Count("sensors"), "7");
  auto loaded = store_->Load("second");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(MakeExperiment("second", 7, 6), *loaded);
}

TEST_F(ListDeleteTest, DeleteOfUnknownNameIsNotFound) {
  Status st = store_->Delete("ghost");
  EXPECT_EQ(st.code(), StatusCode::kNotFound);
  EXPECT_EQ(st.message(), "no experiment named 'ghost'");
}

TEST_F(ListDeleteTest, DeletedNameCanBeImportedAgain) {
  ASSERT_TRUE(store_->Import(MakeExperiment("again", 2, 3)).ok());
  ASSERT_TRUE(store_->Delete("again").ok());
  const core::Experiment bigger = MakeExperiment("again", 6, 5);
  ASSERT_TRUE(store_->Import(bigger).ok());
  auto loaded = store_->Load("again");
  ASSERT_TRUE(loaded.ok());
  testing::ExpectSameExperiment(bigger, *loaded);
}

}  // namespace
}  // namespace ts::store
