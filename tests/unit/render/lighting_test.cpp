#include "ts/render/lighting.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ts::render {
namespace {

TemperatureGrid Column() {
  TemperatureGrid g;
  g.origin_m = {0, -4, 0};
  g.spacing_m = {10, 4, 2};
  g.nx = 3, g.ny = 3, g.nz = 4;  // z = 0, 2, 4, 6
  g.values_c.assign(g.size(), 20.0f);
  return g;
}

TEST(LightingTest, LampDimsByTheSmokeInTheColumnBelowIt) {
  TemperatureGrid g = Column();
  std::vector<float> k(g.size(), 0.0f);
  for (int j = 0; j < 3; ++j)
    for (int z = 0; z < 4; ++z) k[g.Index(2, j, z)] = 0.25f;  // smoke at x = 20 only
  const std::vector<glm::vec3> lamps = {{0, 0, 6}, {20, 0, 6}};
  const std::vector<float> i = LampIntensities(lamps, g, k);
  EXPECT_FLOAT_EQ(i[0], 1.0f);
  EXPECT_NEAR(i[1], std::exp(-0.25f * 6.0f), 1e-5f);
}

TEST(LightingTest, FlickerStaysInItsBand) {
  float lo = 1, hi = 0;
  for (float t = 0; t < 20; t += 0.01f) lo = std::min(lo, FireFlicker(t, 1.0f)), hi = std::max(hi, FireFlicker(t, 1.0f));
  EXPECT_GE(lo, 0.7f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.1f);
}

TEST(LightingTest, FlickerRunsAtTheGivenFrequency) {
  // Twice the frequency: the same flicker at half the time.
  for (float t = 0; t < 5; t += 0.37f) EXPECT_NEAR(FireFlicker(t, 2.0f), FireFlicker(2.0f * t, 1.0f), 1e-4f);
}

TEST(LightingTest, AFireBoxOfOneSquareMetrePuffsAtCetegenAndAhmedsFrequency) {
  TunnelScene scene;
  scene.fire_size_m = {1.0f, 1.0f, 0.5f};
  // D = sqrt(4 / pi) = 1.128 m: f = 1.5 / sqrt(1.128) = 1.412 Hz.
  EXPECT_NEAR(PuffingFrequencyHz(scene), 1.412f, 0.002f);
  scene.fire_size_m = {15.3f, 3.6f, 0.6f};  // Memorial's pans: D = 8.38 m, 0.518 Hz
  EXPECT_NEAR(PuffingFrequencyHz(scene), 0.518f, 0.002f);
}

TEST(LightingTest, TheHeatReleaseShareFollowsTheCurveOverItsPeak) {
  TunnelScene scene;
  scene.hrr_times_s = {0, 10, 20, 30};
  scene.hrr_kw = {0, 50000, NAN, 100000};
  const float peak = *HeatReleasePeakKw(scene);
  EXPECT_FLOAT_EQ(peak, 100000.0f);
  EXPECT_NEAR(*HeatReleaseShare(scene, peak, 5), 0.25f, 1e-6f);
  EXPECT_NEAR(*HeatReleaseShare(scene, peak, 20), 0.75f, 1e-6f);  // the missing sample skipped
  EXPECT_NEAR(*HeatReleaseShare(scene, peak, -5), 0.0f, 1e-6f);   // held at the ends
  EXPECT_NEAR(*HeatReleaseShare(scene, peak, 99), 1.0f, 1e-6f);
}

TEST(LightingTest, NoHeatReleaseShareWithoutAUsableCurve) {
  TunnelScene scene;
  EXPECT_FALSE(HeatReleasePeakKw(scene).has_value());
  EXPECT_FALSE(HeatReleaseShare(scene, 1000.0f, 5).has_value());
  scene.hrr_times_s = {0, 10};
  scene.hrr_kw = {NAN, 0.0f};
  EXPECT_FALSE(HeatReleasePeakKw(scene).has_value());
}

TEST(LightingTest, DownstreamIsWhereTheGasIsHotter) {
  TemperatureGrid g;
  g.spacing_m = {5, 1, 1};
  g.nx = 21, g.ny = 2, g.nz = 2;
  for (int i = 0; i < g.nx; ++i)
    for (int n = 0; n < 4; ++n) g.values_c.push_back(i > 10 ? 200.0f : 30.0f);
  EXPECT_EQ(DownstreamSign(g, g.values_c, 50, 20), 1);
  std::reverse(g.values_c.begin(), g.values_c.end());
  EXPECT_EQ(DownstreamSign(g, g.values_c, 50, 20), -1);
  g.values_c.assign(g.size(), 20.0f);
  EXPECT_EQ(DownstreamSign(g, g.values_c, 50, 20), 0);
}

}  // namespace
}  // namespace ts::render
