#include "scale_text.h"

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

client::ExperimentMetadata ModelTunnel(double scale_factor) {
  client::ExperimentMetadata m;
  m.scale = scale_factor > 1 ? "model" : "full";
  m.scale_factor = scale_factor;
  m.tunnel_size_m = {10, 0.4, 0.3};
  m.start_time_s = 0;
  m.end_time_s = 120;
  return m;
}

TEST(ScaleTextTest, AModelShowsModelUnitsWithFullScaleBeside) {
  const auto m = ModelTunnel(20);
  EXPECT_EQ(ScaleLine(m), "model scale 1:20 (Froude): full scale = lengths x 20, times x 4.47");
  // t_full = t_model * sqrt(20); lengths x 20.
  EXPECT_EQ(TimeLine(m, 60), "time 60.0 s  (0 .. 120 s); full scale 268.3 s");
  EXPECT_EQ(CameraLine(m, {1.25f, 0.0f, 0.085f}), "camera x 1.25  y 0.00  z 0.09 m; full scale x 25.0  y 0.0  z 1.7 m");
  EXPECT_EQ(TunnelLine(m), "tunnel 10.00 x 0.40 x 0.30 m (full scale 200.0 x 8.0 x 6.0 m)");
}

TEST(ScaleTextTest, TheMeasuredHeatReleaseIsShownAtThePlayhead) {
  auto m = ModelTunnel(1);
  m.hrr_times_s = {0, 100};
  m.hrr_kw = {0, 100000};
  EXPECT_EQ(HeatReleaseLine(m, 50), "heat release 50.0 MW (measured)");
  m.hrr_kw = {0, 10};
  EXPECT_EQ(HeatReleaseLine(m, 50), "heat release 5.0 kW (measured)");
  m.hrr_kw.clear();
  EXPECT_EQ(HeatReleaseLine(m, 50), "");
}

TEST(ScaleTextTest, AModelsHeatReleaseHasItsFroudeScaledFullScaleBeside) {
  auto m = ModelTunnel(10);
  m.hrr_times_s = {0};
  m.hrr_kw = {15};  // 15 kW x 10^2.5 = 4.74 MW
  EXPECT_EQ(HeatReleaseLine(m, 3), "heat release 15.0 kW (measured); full scale 4.7 MW");
}

TEST(ScaleTextTest, FullScaleShowsNoEquivalents) {
  auto m = ModelTunnel(1);
  m.tunnel_size_m = {853.4, 8.8, 7.9};
  m.end_time_s = 1800;
  EXPECT_EQ(ScaleLine(m), "");
  EXPECT_EQ(TimeLine(m, 1200), "time 1200.0 s  (0 .. 1800 s)");
  EXPECT_EQ(CameraLine(m, {600, 1.5f, 1.7f}), "camera x 600.0  y 1.5  z 1.7 m");
}

TEST(ScaleTextTest, LengthsOfASmallTunnelKeepTheirDecimals) {
  // A model imported as full scale (an FDS case without a scale) still shows centimetres.
  const auto m = ModelTunnel(1);
  EXPECT_EQ(LengthDecimals(m), 2);
  EXPECT_EQ(CameraLine(m, {6.0f, 0.1f, 0.1f}), "camera x 6.00  y 0.10  z 0.10 m");
  auto tiny = m;
  tiny.tunnel_size_m = {2, 0.2, 0.15};
  EXPECT_EQ(LengthDecimals(tiny), 3);
}

}  // namespace
}  // namespace ts::viewer
