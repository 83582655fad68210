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
  for (float t = 0; t < 20; t += 0.01f) lo = std::min(lo, FireFlicker(t)), hi = std::max(hi, FireFlicker(t));
  EXPECT_GE(lo, 0.7f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.1f);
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
