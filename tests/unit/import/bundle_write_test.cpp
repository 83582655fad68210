#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "test_files.h"
#include "ts/import/bundle.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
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

// Bit-for-bit equality, so NaN equals NaN and 0.0 differs from -0.0.
template <typename T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void ExpectSameInfo(const core::ExperimentInfo& a, const core::ExperimentInfo& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.scale_factor, b.scale_factor);
  EXPECT_EQ(a.tunnel.length_m, b.tunnel.length_m);
  EXPECT_EQ(a.tunnel.width_m, b.tunnel.width_m);
  EXPECT_EQ(a.tunnel.height_m, b.tunnel.height_m);
  EXPECT_EQ(a.tunnel.cross_section, b.tunnel.cross_section);
  EXPECT_EQ(a.fire.base_centre, b.fire.base_centre);
  EXPECT_EQ(a.fire.size_m, b.fire.size_m);
  EXPECT_EQ(a.fire.peak_hrr_kw, b.fire.peak_hrr_kw);
  EXPECT_EQ(a.ventilation.kind, b.ventilation.kind);
  EXPECT_EQ(a.ventilation.velocity_m_s, b.ventilation.velocity_m_s);
  EXPECT_EQ(a.ventilation.direction, b.ventilation.direction);
  EXPECT_EQ(a.thresholds.fire_temperature_c, b.thresholds.fire_temperature_c);
  EXPECT_EQ(a.thresholds.visibility_factor, b.thresholds.visibility_factor);
  EXPECT_EQ(a.thresholds.max_visibility_m, b.thresholds.max_visibility_m);
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_EQ(a.derivation, b.derivation);
}

void ExpectSameSeries(const core::Experiment& a, const core::Experiment& b) {
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    const core::Sensor& x = a.sensors[i];
    const core::Sensor& y = b.sensors[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.quantity, y.quantity);
    EXPECT_EQ(x.position, y.position);
    EXPECT_TRUE(SameBits(x.series.times_s, y.series.times_s)) << x.id;
    EXPECT_TRUE(SameBits(x.series.values, y.series.values)) << x.id;
  }
  ASSERT_EQ(a.signals.size(), b.signals.size());
  for (std::size_t i = 0; i < a.signals.size(); ++i) {
    EXPECT_EQ(a.signals[i].name, b.signals[i].name);
    EXPECT_TRUE(SameBits(a.signals[i].series.times_s, b.signals[i].series.times_s));
    EXPECT_TRUE(SameBits(a.signals[i].series.values, b.signals[i].series.values));
  }
}

TEST_F(BundleWriteTest, SampleRoundTripsExactly) {
  core::Experiment sample = ReadSample();
  ASSERT_EQ(sample.sensors.size(), 214u);
  core::Experiment back = RoundTrip(sample);
  ExpectSameInfo(sample.info, back.info);
  ExpectSameSeries(sample, back);
}

TEST_F(BundleWriteTest, MissingSamplesStayMissing) {
  core::Experiment sample = ReadSample();
  ASSERT_GE(sample.sensors.size(), 3u);
  sample.sensors[0].series.values[0] = kNaN;
  sample.sensors[2].series.values[40] = kNaN;
  sample.signals[0].series.values[85] = kNaN;
  core::Experiment back = RoundTrip(sample);
  ExpectSameSeries(sample, back);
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
  ExpectSameInfo(e.info, back.info);
  ExpectSameSeries(e, back);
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
