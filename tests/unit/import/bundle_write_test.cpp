#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_files.h"
#include "ts/import/bundle.h"
#include "ts/testing/same_experiment.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
using ::ts::testing::ExpectSameExperiment;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

class BundleWriteTest : public ::testing::Test {
 protected:
  core::Experiment ReadSample() {
    Result<core::Experiment> e = ReadBundle(fs::path(TS_SAMPLES_DIR) / "memorial-615b");
    EXPECT_TRUE(e.ok()) << e.status().ToString();
    return e.ok() ? std::move(e).value() : core::Experiment{};
  }
  // Writes `e` and reads it back.
  core::Experiment RoundTrip(const core::Experiment& e) {
    Status written = WriteBundle(e, tmp_.path() / "out");
    EXPECT_TRUE(written.ok()) << written.ToString();
    Result<core::Experiment> back = ReadBundle(tmp_.path() / "out");
    EXPECT_TRUE(back.ok()) << back.status().ToString();
    return back.ok() ? std::move(back).value() : core::Experiment{};
  }

  testing::TempDir tmp_;
};

TEST_F(BundleWriteTest, SampleRoundTripsExactly) {
  core::Experiment sample = ReadSample();
  ASSERT_EQ(sample.sensors.size(), 214u);
  core::Experiment back = RoundTrip(sample);
  ExpectSameExperiment(sample, back);
}

TEST_F(BundleWriteTest, MissingSamplesStayMissing) {
  core::Experiment sample = ReadSample();
  ASSERT_GE(sample.sensors.size(), 3u);
  sample.sensors[0].series.values[0] = kNaN;
  sample.sensors[2].series.values[40] = kNaN;
  sample.signals[0].series.values[85] = kNaN;
  core::Experiment back = RoundTrip(sample);
  ExpectSameExperiment(sample, back);
  EXPECT_TRUE(std::isnan(back.sensors[2].series.values[40]));
  EXPECT_FALSE(std::isnan(back.sensors[2].series.values[39]));
}

TEST_F(BundleWriteTest, AwkwardNumbersAndTextRoundTrip) {
  core::Experiment e = ReadSample();
  e.sensors.resize(2);
  e.signals.clear();
  e.info.description =
      "quote \" backslash \\ tab \t newline \n unicode \xC2\xB0"
      "C";
  e.info.ranges["odd key"] = {-1e-300, 1e300};
  core::Series& s = e.sensors[0].series;
  s.times_s = {7e-5, 0.1, 1.0 / 3.0, 12345.678901234567};
  s.values = {0.1f, 1e-38f, std::numeric_limits<float>::denorm_min(), -0.0f};
  e.sensors[1].series = s;
  e.sensors[1].series.values = {std::numeric_limits<float>::max(), 1.0f / 3.0f, -7.25f, kNaN};
  core::Experiment back = RoundTrip(e);
  ExpectSameExperiment(e, back);
}

TEST_F(BundleWriteTest, SensorsWithDifferentTimesAreWrittenWide) {
  core::Experiment e = ReadSample();
  e.sensors.resize(2);
  e.signals.clear();
  e.sensors[0].series = {{0.0, 2.0}, {1.0f, 2.0f}};
  e.sensors[1].series = {{1.0, 2.0, 3.0}, {10.0f, 20.0f, 30.0f}};
  core::Experiment back = RoundTrip(e);
  ASSERT_EQ(back.sensors.size(), 2u);
  EXPECT_EQ(back.sensors[0].series.times_s, (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  const std::vector<float>& a = back.sensors[0].series.values;
  EXPECT_TRUE(a[0] == 1.0f && std::isnan(a[1]) && a[2] == 2.0f && std::isnan(a[3]));
  const std::vector<float>& b = back.sensors[1].series.values;
  EXPECT_TRUE(std::isnan(b[0]) && b[1] == 10.0f && b[3] == 30.0f);
}

TEST_F(BundleWriteTest, ReplacesAnEarlierExport) {
  core::Experiment e = ReadSample();
  ASSERT_TRUE(WriteBundle(e, tmp_.path() / "out").ok());
  e.signals.clear();
  e.sensors.resize(10);
  core::Experiment back = RoundTrip(e);
  EXPECT_EQ(back.sensors.size(), 10u);
  EXPECT_TRUE(back.signals.empty());
  EXPECT_FALSE(fs::exists(tmp_.path() / "out" / "signals.csv"));
}

TEST_F(BundleWriteTest, RefusesSeriesOfUnequalLength) {
  core::Experiment e = ReadSample();
  e.sensors[3].series.values.pop_back();
  Status s = WriteBundle(e, tmp_.path() / "out");
  EXPECT_TRUE(testing::ErrorMentions(s, {"sensor " + e.sensors[3].id}));
}

}  // namespace
}  // namespace ts::import
