#include "ts/testing/same_experiment.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

namespace ts::testing {
namespace {

template <typename T, typename Bits>
::testing::AssertionResult CompareBits(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << "lengths differ: " << a.size() << " vs " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<Bits>(a[i]) != std::bit_cast<Bits>(b[i]))
      return ::testing::AssertionFailure() << "sample " << i << " differs: " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

void ExpectSameSeries(const core::Series& expected, const core::Series& actual, const std::string& what) {
  EXPECT_TRUE(SameBits(expected.times_s, actual.times_s)) << what << " times";
  EXPECT_TRUE(SameBits(expected.values, actual.values)) << what << " values";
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

}  // namespace

::testing::AssertionResult SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return CompareBits<double, std::uint64_t>(a, b);
}

::testing::AssertionResult SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return CompareBits<float, std::uint32_t>(a, b);
}

void ExpectSameExperiment(const core::Experiment& expected, const core::Experiment& actual) {
  ExpectSameInfo(expected.info, actual.info);
  ASSERT_EQ(expected.sensors.size(), actual.sensors.size());
  for (std::size_t i = 0; i < expected.sensors.size(); ++i) {
    const core::Sensor& s = expected.sensors[i];
    const core::Sensor& t = actual.sensors[i];
    EXPECT_EQ(s.id, t.id) << "sensor " << i;
    EXPECT_EQ(s.kind, t.kind) << s.id;
    EXPECT_EQ(s.quantity, t.quantity) << s.id;
    EXPECT_EQ(s.position, t.position) << s.id;
    ExpectSameSeries(s.series, t.series, "sensor " + s.id);
  }
  ASSERT_EQ(expected.signals.size(), actual.signals.size());
  for (std::size_t i = 0; i < expected.signals.size(); ++i) {
    EXPECT_EQ(expected.signals[i].name, actual.signals[i].name);
    ExpectSameSeries(expected.signals[i].series, actual.signals[i].series, "signal " + expected.signals[i].name);
  }
}

}  // namespace ts::testing
