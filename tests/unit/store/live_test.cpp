// Live experiments in the store: created without readings, grown by appends of rows (duplicates
// dropped, conflicts and late rows refused, all or nothing), loaded with the rows so far, and closed
// into the experiment an import of the same rows stores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "store_test_support.h"

namespace ts::store::testing {
namespace {

// MakeExperiment with every sensor on one time column (a logger's table) and its signal on another.
core::Experiment Logged(const std::string& name) {
  core::Experiment e = MakeExperiment(name, 6, 12);
  for (core::Sensor& s : e.sensors) s.series.times_s = e.sensors[1].series.times_s;
  return e;
}

core::Experiment WithoutSeries(core::Experiment e) {
  for (core::Sensor& s : e.sensors) s.series = {};
  for (core::Signal& s : e.signals) s.series = {};
  return e;
}

// Rows [from, to) of the readings of `e`, every sensor's column.
LiveRows Readings(const core::Experiment& e, std::size_t from, std::size_t to) {
  LiveRows rows;
  rows.source = "readings.csv";
  rows.first_line = static_cast<std::int64_t>(from) + 2;
  for (const core::Sensor& s : e.sensors) rows.column_names.push_back(s.id);
  for (std::size_t r = from; r < to; ++r) {
    rows.times_s.push_back(e.sensors[0].series.times_s[r]);
    for (const core::Sensor& s : e.sensors) rows.values.push_back(s.series.values[r]);
  }
  return rows;
}

LiveRows Signals(const core::Experiment& e) {
  LiveRows rows;
  rows.table = LiveTable::kSignals;
  rows.source = "signals.csv";
  rows.column_names = {e.signals[0].name};
  rows.times_s = e.signals[0].series.times_s;
  rows.values = e.signals[0].series.values;
  return rows;
}

class LiveStoreTest : public StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
    Status created = store_->CreateLive(WithoutSeries(full_), 5.0);
    ASSERT_TRUE(created.ok()) << created.ToString();
  }
  core::Experiment full_ = Logged("live");
  std::unique_ptr<ExperimentStore> store_;
};

TEST_F(LiveStoreTest, ANewLiveExperimentIsListedLiveWithoutRows) {
  auto live = store_->Live("live");
  ASSERT_TRUE(live.ok()) << live.status().ToString();
  EXPECT_TRUE(live->live);
  EXPECT_EQ(live->late_window_s, 5.0);
  EXPECT_EQ(live->readings.rows, 0);
  auto list = store_->List();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_TRUE((*list)[0].live);
}

TEST_F(LiveStoreTest, RowsAppendedInBatchesLoadAsOneSeriesPerSensor) {
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 5)).ok());
  auto appended = store_->AppendLive("live", Readings(full_, 5, 9));
  ASSERT_TRUE(appended.ok()) << appended.status().ToString();
  EXPECT_EQ(appended->appended, 4);
  EXPECT_EQ(appended->table.rows, 9);
  EXPECT_EQ(appended->table.until_s, full_.sensors[0].series.times_s[8]);
  auto loaded = store_->Load("live");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  for (std::size_t s = 0; s < full_.sensors.size(); ++s) {
    ASSERT_EQ(loaded->sensors[s].series.times_s.size(), 9u);
    for (std::size_t r = 0; r < 9; ++r) {
      const float want = full_.sensors[s].series.values[r], got = loaded->sensors[s].series.values[r];
      EXPECT_TRUE(want == got || (std::isnan(want) && std::isnan(got))) << s << " " << r;
    }
  }
}

TEST_F(LiveStoreTest, ALateRowWithinTheWindowIsPutInItsPlace) {
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 4)).ok());
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 6, 9)).ok());
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 4, 6)).ok());  // 0.2 s late: within 5 s
  auto loaded = store_->Load("live");
  ASSERT_TRUE(loaded.ok());
  std::vector<double> want(full_.sensors[0].series.times_s.begin(), full_.sensors[0].series.times_s.begin() + 9);
  EXPECT_EQ(loaded->sensors[3].series.times_s, want);
}

TEST_F(LiveStoreTest, ARowSentAgainIsDroppedAsADuplicate) {
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 6)).ok());
  auto again = store_->AppendLive("live", Readings(full_, 3, 8));
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  EXPECT_EQ(again->duplicates, 3);
  EXPECT_EQ(again->appended, 2);
  EXPECT_EQ(again->table.rows, 8);
}

TEST_F(LiveStoreTest, ARowAtAStoredTimeWithOtherValuesRefusesTheBatchNamingLineAndColumn) {
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 6)).ok());
  const std::string before = Dump(db_file());
  LiveRows rows = Readings(full_, 5, 8);
  rows.values[2] += 1.0f;  // row 0 (line 7), column S2
  auto refused = store_->AppendLive("live", rows);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("readings.csv:7: column S2"), std::string::npos)
      << refused.status().message();
  EXPECT_EQ(Dump(db_file()), before);
}

TEST_F(LiveStoreTest, ARowFurtherBehindThanTheLateWindowIsRefusedAndNothingStored) {
  LiveRows first = Readings(full_, 0, 1);
  first.times_s = {20.0};
  ASSERT_TRUE(store_->AppendLive("live", first).ok());
  LiveRows rows = Readings(full_, 0, 2);
  rows.times_s = {10.0, 30.0};  // 10 s behind the newest stored with a 5 s window: too late
  const std::string before = Dump(db_file());
  auto refused = store_->AppendLive("live", rows);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("readings.csv:2: column time_s"), std::string::npos)
      << refused.status().message();
  EXPECT_EQ(Dump(db_file()), before);
}

TEST_F(LiveStoreTest, AnInfiniteValueIsRefused) {
  LiveRows rows = Readings(full_, 0, 3);
  rows.values[7] = std::numeric_limits<float>::infinity();  // row 1, column S1
  auto refused = store_->AppendLive("live", rows);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("readings.csv:3: column S1"), std::string::npos)
      << refused.status().message();
  EXPECT_EQ(store_->Live("live")->readings.rows, 0);
}

TEST_F(LiveStoreTest, ABatchMaySpanMoreThanTheLateWindow) {
  LiveRows rows = Readings(full_, 0, 2);
  rows.times_s = {0.0, 100.0};
  EXPECT_TRUE(store_->AppendLive("live", rows).ok());
}

TEST_F(LiveStoreTest, ClosedItEqualsTheImportOfTheSameRows) {
  // Out of order across batches and sent twice in part, as a feeder resuming would.
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 7)).ok());
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 9, 12)).ok());
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 5, 10)).ok());
  ASSERT_TRUE(store_->AppendLive("live", Signals(full_)).ok());
  auto closed = store_->CloseLive("live");
  ASSERT_TRUE(closed.ok()) << closed.status().ToString();
  EXPECT_EQ(closed->sensor_count, full_.sensors.size());
  EXPECT_FALSE(store_->Live("live")->live);
  auto loaded = store_->Load("live");
  ASSERT_TRUE(loaded.ok());
  ExpectSameExperiment(full_, *loaded);
  // And the same as what an import stores, read back (another store, the same rows).
  auto other = ExperimentStore::Open(dir_.path() / "imported.db");
  ASSERT_TRUE(other.ok());
  ASSERT_TRUE((*other)->Import(full_).ok());
  ExpectSameExperiment(*(*other)->Load("live"), *loaded);
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM live_rows"), "0");
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM timebases"),
            QueryText(dir_.path() / "imported.db", "SELECT COUNT(*) FROM timebases"));
}

TEST_F(LiveStoreTest, AClosedOrImportedExperimentTakesNoRows) {
  ASSERT_TRUE(store_->CloseLive("live").ok());
  auto refused = store_->AppendLive("live", Readings(full_, 0, 2));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("is not live"), std::string::npos);
  EXPECT_FALSE(store_->CloseLive("live").ok());
  EXPECT_EQ(store_->AppendLive("nope", Readings(full_, 0, 2)).status().code(), StatusCode::kNotFound);
}

TEST_F(LiveStoreTest, RowsSurviveReopeningTheFile) {
  ASSERT_TRUE(store_->AppendLive("live", Readings(full_, 0, 6)).ok());
  store_.reset();
  auto reopened = OpenStore();
  ASSERT_NE(reopened, nullptr);
  EXPECT_EQ(reopened->Live("live")->readings.rows, 6);
  EXPECT_EQ(reopened->Load("live")->sensors[0].series.times_s.size(), 6u);
}

TEST_F(LiveStoreTest, ALiveExperimentMustStartWithoutSamples) {
  Status refused = store_->CreateLive(Logged("with-rows"), 5.0);
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(store_->CreateLive(WithoutSeries(full_), 5.0).code(), StatusCode::kAlreadyExists);
}

}  // namespace
}  // namespace ts::store::testing
