#include <cmath>
#include <limits>
#include <string>

#include "store_test_support.h"

namespace ts::store {
namespace {

using testing::ExecRaw;
using testing::MakeExperiment;
using testing::QueryText;

class ImportLoadTest : public testing::StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
  }
  // Imports `e` and loads it back by name; fails the test on any error.
  core::Experiment RoundTrip(const core::Experiment& e) {
    Status imported = store_->Import(e);
    EXPECT_TRUE(imported.ok()) << imported.ToString();
    auto loaded = store_->Load(e.info.name);
    EXPECT_TRUE(loaded.ok()) << loaded.status().ToString();
    return loaded.ok() ? *loaded : core::Experiment{};
  }

  std::unique_ptr<ExperimentStore> store_;
};

TEST_F(ImportLoadTest, RoundTripsEveryFieldAndSampleBitForBit) {
  const core::Experiment e = MakeExperiment("tunnel-a_1");
  testing::ExpectSameExperiment(e, RoundTrip(e));
}

TEST_F(ImportLoadTest, AbsentOptionalsAndEmptySeriesRoundTrip) {
  core::Experiment e = MakeExperiment("sparse", 3, 5);
  e.info.fire.peak_hrr_kw.reset();
  e.info.ventilation = core::Ventilation{"none", std::nullopt, "+x"};
  e.info.ranges.clear();
  e.info.derivation.clear();
  e.sensors[1].series = {};
  const core::Experiment loaded = RoundTrip(e);
  testing::ExpectSameExperiment(e, loaded);
  EXPECT_FALSE(loaded.info.fire.peak_hrr_kw.has_value());
  EXPECT_FALSE(loaded.info.ventilation.velocity_m_s.has_value());
}

TEST_F(ImportLoadTest, TheIgnitionTimeRoundTripsAndListsWithItsDefault) {
  core::Experiment lit = MakeExperiment("lit");
  lit.info.fire.ignition_s = 12.5;
  EXPECT_EQ(RoundTrip(lit).info.fire.ignition_s, 12.5);
  const core::Experiment plain = MakeExperiment("plain");
  EXPECT_FALSE(RoundTrip(plain).info.fire.ignition_s.has_value());
  auto list = store_->List();
  ASSERT_TRUE(list.ok());
  EXPECT_EQ((*list)[0].ignition_s, 12.5);
  EXPECT_EQ((*list)[1].ignition_s, core::RecordSpan(plain).min);  // the first sample stands in
}

TEST_F(ImportLoadTest, NaNDropoutsStayAtTheirPositions) {
  core::Experiment e = MakeExperiment("dropouts", 1, 6);
  e.sensors[0].series.values = {1.0f,
                                std::numeric_limits<float>::quiet_NaN(),
                                3.0f,
                                -std::numeric_limits<float>::quiet_NaN(),
                                std::numeric_limits<float>::infinity(),
                                std::numeric_limits<float>::quiet_NaN()};
  const core::Experiment loaded = RoundTrip(e);
  ASSERT_EQ(loaded.sensors.size(), 1u);
  const auto& v = loaded.sensors[0].series.values;
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_TRUE(std::isnan(v[1]) && std::isnan(v[3]) && std::isnan(v[5]));
  EXPECT_TRUE(std::signbit(v[3]));
  EXPECT_EQ(v[4], std::numeric_limits<float>::infinity());
}

TEST_F(ImportLoadTest, SeriesAreStoredAsLittleEndianBlobs) {
  core::Experiment e = MakeExperiment("bytes", 1, 2);
  e.sensors[0].series = {{1.5, 2.0}, {1.0f, std::numeric_limits<float>::quiet_NaN()}};
  ASSERT_TRUE(store_->Import(e).ok());
  EXPECT_EQ(QueryText(db_file(), "SELECT hex(t.times) FROM sensors s JOIN timebases t ON t.id = s.timebase_id"),
            "000000000000F83F0000000000000040");
  EXPECT_EQ(QueryText(db_file(), "SELECT hex(\"values\") FROM sensors"), "0000803F0000C07F");
  EXPECT_EQ(QueryText(db_file(), "SELECT sample_count FROM sensors"), "2");
}

TEST_F(ImportLoadTest, SeriesWithTheSameTimesShareOneTimeColumn) {
  // Sensor 0 has its own times, sensors 1-4 share one column, the signal has a third.
  ASSERT_TRUE(store_->Import(MakeExperiment("shared-times", 5, 10)).ok());
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM timebases"), "3");
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(DISTINCT timebase_id) FROM sensors"), "2");
}

TEST_F(ImportLoadTest, MetadataIsQueryableInColumns) {
  ASSERT_TRUE(store_->Import(MakeExperiment("columns")).ok());
  EXPECT_EQ(QueryText(db_file(), "SELECT ventilation_direction FROM experiments WHERE scale = 'model'"), "-x");
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM sensors WHERE quantity = 'temperature' AND unit = 'C'"), "2");
  EXPECT_EQ(QueryText(db_file(), "SELECT value FROM derivation WHERE key = 'ambient_temperature_c'"), "18.5");
}

TEST_F(ImportLoadTest, MemorialSizedExperimentLoadsInFull) {
  const core::Experiment e = MakeExperiment("memorial-sized", 214, 86);
  const core::Experiment loaded = RoundTrip(e);
  ASSERT_EQ(loaded.sensors.size(), 214u);
  EXPECT_EQ(loaded.sensors.back().series.values.size(), 86u);
  testing::ExpectSameExperiment(e, loaded);
}

TEST_F(ImportLoadTest, UnknownNameIsNotFound) {
  auto loaded = store_->Load("nope");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(loaded.status().message(), "no experiment named 'nope'");
}

TEST_F(ImportLoadTest, MismatchedSeriesLengthsAreRefused) {
  core::Experiment e = MakeExperiment("ragged", 3, 8);
  e.sensors[2].series.values.pop_back();
  Status st = store_->Import(e);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("'ragged' sensor 'S2'"), std::string::npos) << st.message();
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM experiments"), "0");
}

TEST_F(ImportLoadTest, TruncatedValuesBlobIsReportedWithExperimentAndSensor) {
  ASSERT_TRUE(store_->Import(MakeExperiment("damaged")).ok());
  // The schema's CHECK would refuse this write; a damaged file has no such guard.
  ExecRaw(db_file(),
          "PRAGMA ignore_check_constraints = ON; "
          "UPDATE sensors SET \"values\" = substr(\"values\", 1, 10) WHERE sensor_id = 'S3'");
  auto loaded = store_->Load("damaged");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kIoError);
  EXPECT_NE(loaded.status().message().find("experiment 'damaged' sensor 'S3'"), std::string::npos)
      << loaded.status().message();
}

TEST_F(ImportLoadTest, CorruptTimesBlobIsReportedWithExperimentAndSensor) {
  ASSERT_TRUE(store_->Import(MakeExperiment("bad-times")).ok());
  ExecRaw(db_file(),
          "PRAGMA ignore_check_constraints = ON; "
          "UPDATE timebases SET times = x'00' WHERE id = (SELECT timebase_id FROM sensors WHERE sensor_id = 'S0')");
  auto loaded = store_->Load("bad-times");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kIoError);
  EXPECT_NE(loaded.status().message().find("experiment 'bad-times' sensor 'S0'"), std::string::npos)
      << loaded.status().message();
}

}  // namespace
}  // namespace ts::store
