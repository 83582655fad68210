// Replace swaps an experiment in one transaction: afterwards the store holds the new one whole,
// and a replace that fails leaves the old one exactly as it was.
#include <string>

#include "store_test_support.h"
#include "ts/testing/same_experiment.h"

namespace ts::store {
namespace {

using testing::MakeExperiment;
using testing::QueryText;

class ReplaceTest : public testing::StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
  }
  std::unique_ptr<ExperimentStore> store_;
};

TEST_F(ReplaceTest, ReplacesTheStoredExperimentWhole) {
  ASSERT_TRUE(store_->Import(MakeExperiment("tunnel", 6, 12)).ok());
  const core::Experiment newer = MakeExperiment("tunnel", 3, 5);
  ASSERT_TRUE(store_->Replace(newer).ok());
  auto loaded = store_->Load("tunnel");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  ts::testing::ExpectSameExperiment(newer, *loaded);
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM sensors"), "3");
}

TEST_F(ReplaceTest, StoresANewNameAsAnImportWould) {
  ASSERT_TRUE(store_->Replace(MakeExperiment("fresh", 2, 3)).ok());
  auto list = store_->List();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ((*list)[0].name, "fresh");
}

TEST_F(ReplaceTest, AFailedReplaceLeavesTheOldExperiment) {
  const core::Experiment old = MakeExperiment("tunnel", 6, 12);
  ASSERT_TRUE(store_->Import(old).ok());
  const std::string before = testing::Dump(db_file());
  core::Experiment broken = MakeExperiment("tunnel", 3, 5);
  broken.sensors.push_back(broken.sensors.front());  // a duplicate sensor id: refused by the schema or the check
  EXPECT_FALSE(store_->Replace(broken).ok());
  EXPECT_EQ(testing::Dump(db_file()), before);
}

}  // namespace
}  // namespace ts::store
