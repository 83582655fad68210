#include "ts/render/smoke_optics.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace ts::render {
namespace {

TEST(SmokeOpticsTest, OpticalDensityTimesLnTenIsExtinction) {
  EXPECT_NEAR(ExtinctionFromOpticalDensity(1.0f), 2.302585f, 1e-5f);
  EXPECT_NEAR(ExtinctionFromOpticalDensity(0.1f), 0.2302585f, 1e-6f);
}

TEST(SmokeOpticsTest, SliceOpacityIsBeerLambertOverTheSpacing) {
  EXPECT_NEAR(SliceOpacity(0.5f, 2.0f), 1.0f - std::exp(-1.0f), 1e-6f);
  EXPECT_EQ(SliceOpacity(0.0f, 8.0f), 0.0f);
  EXPECT_EQ(SliceOpacity(std::nanf(""), 8.0f), 0.0f);
  // n slices of the same smoke pass what one slab of n times the depth passes.
  const float through_four = std::pow(1.0f - SliceOpacity(0.3f, 2.0f), 4.0f);
  EXPECT_NEAR(through_four, std::exp(-0.3f * 8.0f), 1e-5f);
}

TemperatureGrid TinyGrid() {
  TemperatureGrid g;
  g.nx = 2, g.ny = 2, g.nz = 2;
  g.spacing_m = {4, 1, 1};
  g.values_c.assign(8, 20.0f);
  return g;
}

TEST(SmokeOpticsTest, PointExtinctionPrefersExtinctionThenOpticalDensity) {
  TunnelScene scene;
  TemperatureGrid g = TinyGrid();
  g.fields["optical_density"] = std::vector<float>(8, 0.5f);
  EXPECT_NEAR(PointExtinction(g, scene, 4)[3], 0.5f * kLn10, 1e-5f);
  g.fields["extinction"] = std::vector<float>(8, 0.7f);
  EXPECT_NEAR(PointExtinction(g, scene, 4)[3], 0.7f, 1e-6f);
  g.fields["extinction"][2] = std::nanf("");
  EXPECT_EQ(PointExtinction(g, scene, 4)[2], 0.0f);
}

TEST(SmokeOpticsTest, TemperatureOnlyKeyframeGivesSmokeOnlyAboveAmbient) {
  TunnelScene scene;
  scene.ambient_c = 20;
  TemperatureGrid g = TinyGrid();
  g.values_c[5] = 300;
  const std::vector<float> k = PointExtinction(g, scene, 4);
  EXPECT_EQ(k[0], 0.0f);
  EXPECT_GT(k[5], 0.0f);
}

TEST(SmokeOpticsTest, MovingSliceFadesFromPassedSliceToTheNext) {
  const std::vector<float> x = {0, 10, 20, 30};
  auto at_slice = MovingSliceFor(x, 10.0f, 1.0f, 0.3f);
  ASSERT_TRUE(at_slice);
  EXPECT_EQ(at_slice->slice, 1);
  EXPECT_FLOAT_EQ(at_slice->weight, 1.0f);
  EXPECT_FLOAT_EQ(at_slice->x_m, 10.3f);
  auto between = MovingSliceFor(x, 17.5f, 1.0f, 0.3f);
  ASSERT_TRUE(between);
  EXPECT_EQ(between->slice, 1);
  EXPECT_NEAR(between->weight, 0.25f, 1e-6f);
  auto backwards = MovingSliceFor(x, 17.5f, -1.0f, 0.3f);
  ASSERT_TRUE(backwards);
  EXPECT_EQ(backwards->slice, 2);
  EXPECT_NEAR(backwards->weight, 0.75f, 1e-6f);
  EXPECT_FALSE(MovingSliceFor(x, -1.0f, 1.0f, 0.3f));
}

}  // namespace
}  // namespace ts::render
