// The sensor panel's data path against the real tunnelsight-server on 127.0.0.1:0 serving a
// database made from the Memorial Tunnel sample: a picked sensor's series is what the bundle
// stored, sample for sample (missing ones too), and the plot is made from it.
#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "sample_server.h"
#include "sensor_panel.h"
#include "ts/client/client.h"

namespace ts::viewer {
namespace {

using namespace std::chrono_literals;

class ViewerSensorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = testing::StartSampleServer(TS_SERVER_BIN, "viewer-sensors");
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    sample_ = started->release();
  }
  static void TearDownTestSuite() {
    delete sample_;
    sample_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(sample_, nullptr);
    auto c = client::Client::Connect("127.0.0.1", sample_->server.port);
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    auto m = (*c)->GetMetadata(testing::kSampleExperiment);
    ASSERT_TRUE(m.ok()) << m.status().ToString();
    panel_ = std::make_unique<SensorPanel>("127.0.0.1", sample_->server.port, client::TlsOptions{},
                                           testing::kSampleExperiment, m->sensors);
  }
  // The stored sensor of `id`.
  static const core::Sensor* Stored(const std::string& id) {
    for (const auto& s : sample_->experiment.sensors) {
      if (s.id == id) return &s;
    }
    return nullptr;
  }

  static inline testing::SampleServer* sample_ = nullptr;
  std::unique_ptr<SensorPanel> panel_;
};

TEST_F(ViewerSensorTest, PickedSensorSeriesEqualsTheStoredSamples) {
  ASSERT_GE(panel_->sensors().size(), 2u);
  const int pick = static_cast<int>(panel_->sensors().size()) / 2;
  panel_->Pick(pick);
  ASSERT_TRUE(panel_->WaitForSeries(20s));
  ASSERT_TRUE(panel_->status().ok()) << panel_->status().ToString();
  ASSERT_TRUE(panel_->series().has_value());
  const client::SensorSeries& got = *panel_->series();
  const core::Sensor* want = Stored(panel_->sensors()[pick].id);
  ASSERT_NE(want, nullptr);
  EXPECT_EQ(got.id, want->id);
  ASSERT_EQ(got.times_s.size(), want->series.times_s.size());
  ASSERT_EQ(got.values.size(), want->series.values.size());
  for (std::size_t i = 0; i < got.values.size(); ++i) {
    EXPECT_DOUBLE_EQ(got.times_s[i], want->series.times_s[i]) << "sample " << i;
    if (std::isnan(want->series.values[i])) {
      EXPECT_TRUE(std::isnan(got.values[i])) << "sample " << i;
    } else {
      EXPECT_FLOAT_EQ(got.values[i], want->series.values[i]) << "sample " << i;
    }
  }
}

TEST_F(ViewerSensorTest, PlotSpansTheSeriesAndMarksThePlaybackTime) {
  panel_->Pick(0);
  ASSERT_TRUE(panel_->WaitForSeries(20s));
  ASSERT_TRUE(panel_->series().has_value()) << panel_->status().ToString();
  const client::SensorSeries& s = *panel_->series();
  const double mid = 0.5 * (s.times_s.front() + s.times_s.back());
  const SensorPlot plot = MakeSensorPlot(s, mid, 64);
  ASSERT_EQ(plot.values.size(), 64u);
  EXPECT_DOUBLE_EQ(plot.t0_s, s.times_s.front());
  EXPECT_DOUBLE_EQ(plot.t1_s, s.times_s.back());
  EXPECT_NEAR(plot.time_fraction, 0.5, 1e-9);
  EXPECT_EQ(plot.value_label, s.quantity + " (" + s.unit + ")");
  for (float v : plot.values) {
    EXPECT_GE(v, plot.lo);
    EXPECT_LE(v, plot.hi);
  }
}

TEST_F(ViewerSensorTest, PlotHasATimeAxisOfRoundSecondsAcrossIt) {
  panel_->Pick(0);
  ASSERT_TRUE(panel_->WaitForSeries(20s));
  ASSERT_TRUE(panel_->series().has_value()) << panel_->status().ToString();
  const SensorPlot plot = MakeSensorPlot(*panel_->series(), 0, 64);
  const auto ticks = SensorPlotTimeTicks(plot, 5);
  ASSERT_GE(ticks.size(), 2u);
  EXPECT_LE(ticks.size(), 8u);
  double last = -1;
  for (const auto& tick : ticks) {
    EXPECT_GE(tick.fraction, 0.0);
    EXPECT_LE(tick.fraction, 1.0);
    EXPECT_GT(tick.fraction, last);
    last = tick.fraction;
    // The label is the time at that fraction of the plot's span.
    const double t = plot.t0_s + tick.fraction * (plot.t1_s - plot.t0_s);
    EXPECT_NEAR(std::stod(tick.label), t, 1e-3 * (plot.t1_s - plot.t0_s)) << tick.label;
  }
  SensorPlot one_instant = plot;
  one_instant.t1_s = one_instant.t0_s;
  EXPECT_TRUE(SensorPlotTimeTicks(one_instant, 5).empty());  // no span, no axis
}

TEST_F(ViewerSensorTest, UnknownPickShowsNothingAndAsksNothing) {
  panel_->Pick(100000);
  EXPECT_EQ(panel_->picked(), -1);
  EXPECT_FALSE(panel_->WaitForSeries(10ms));
  EXPECT_FALSE(panel_->series().has_value());
}

}  // namespace
}  // namespace ts::viewer
