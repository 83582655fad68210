#include <cmath>
#include <limits>
#include <string>

#include "store_test_support.h"

namespace ts::store {
namespace {

using testing::Dump;
using testing::MakeExperiment;

// Every failing import must leave the file exactly as it was: compared through a dump of every table.
class ImportFailureTest : public testing::ExistingExperimentTest {
 protected:
  void SetUp() override {
    ExistingExperimentTest::SetUp();
    if (HasFatalFailure()) return;
    ASSERT_NE(before_.find("== sensors"), std::string::npos);
  }
  // Imports `e`, expects `code` and a message containing `text`, and the database unchanged.
  void ExpectRefused(const core::Experiment& e, StatusCode code, const std::string& text) {
    Status st = store_->Import(e);
    EXPECT_EQ(st.code(), code) << st.ToString();
    EXPECT_NE(st.message().find(text), std::string::npos) << st.message();
    EXPECT_EQ(Dump(db_file()), before_);
    EXPECT_EQ(store_->Load(e.info.name).status().code(),
              e.info.name == "existing" ? StatusCode::kOk : StatusCode::kNotFound);
  }
};

TEST_F(ImportFailureTest, TakenNameIsRefusedAndNothingChanges) {
  core::Experiment again = MakeExperiment("existing", 2, 3);
  again.info.title = "another title";
  ExpectRefused(again, StatusCode::kAlreadyExists, "experiment 'existing' already exists");
  EXPECT_EQ(store_->Load("existing")->info.title, MakeExperiment("existing").info.title);
}

TEST_F(ImportFailureTest, DuplicatedSensorIdMidwayRollsBackEverything) {
  core::Experiment e = MakeExperiment("dup-sensor", 10, 20);
  e.sensors[7].id = e.sensors[3].id;
  ExpectRefused(e, StatusCode::kInvalidArgument, "sensor 'S3'");
}

TEST_F(ImportFailureTest, NaNPositionMidwayRollsBackEverything) {
  core::Experiment e = MakeExperiment("nan-position", 10, 20);
  e.sensors[5].position.y = std::numeric_limits<double>::quiet_NaN();
  ExpectRefused(e, StatusCode::kInvalidArgument, "sensor 'S5'");
}

TEST_F(ImportFailureTest, DuplicatedSignalAtTheEndRollsBackEverything) {
  core::Experiment e = MakeExperiment("dup-signal", 10, 20);
  e.signals.push_back(e.signals.front());
  ExpectRefused(e, StatusCode::kInvalidArgument, "signal 'hrr_kw'");
}

TEST_F(ImportFailureTest, CheckConstraintViolationIsRefused) {
  core::Experiment e = MakeExperiment("bad-scale");
  e.info.scale = "huge";
  ExpectRefused(e, StatusCode::kInvalidArgument, "CHECK constraint failed");
}

TEST_F(ImportFailureTest, StoreStaysUsableAfterAFailedImport) {
  core::Experiment bad = MakeExperiment("retry", 4, 4);
  bad.sensors[3].id = "S0";
  ASSERT_FALSE(store_->Import(bad).ok());
  bad.sensors[3].id = "S3";
  ASSERT_TRUE(store_->Import(bad).ok());
  auto loaded = store_->Load("retry");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(bad, *loaded);
}

}  // namespace
}  // namespace ts::store
