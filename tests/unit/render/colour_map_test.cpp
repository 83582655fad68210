#include "ts/render/colour_map.h"

#include <gtest/gtest.h>

#include "synthetic_tunnel.h"

namespace ts::render {
namespace {

void ExpectColour(const glm::vec3& got, const glm::vec3& want) { testing::ExpectVecNear(got, want, 1e-5f); }

TEST(ColourMapTest, HsvPrimariesAndSecondaries) {
  ExpectColour(HsvToRgb(0, 1, 1), {1, 0, 0});
  ExpectColour(HsvToRgb(60, 1, 1), {1, 1, 0});
  ExpectColour(HsvToRgb(120, 1, 1), {0, 1, 0});
  ExpectColour(HsvToRgb(180, 1, 1), {0, 1, 1});
  ExpectColour(HsvToRgb(240, 1, 1), {0, 0, 1});
  ExpectColour(HsvToRgb(360, 1, 1), {1, 0, 0});
  ExpectColour(HsvToRgb(90, 0, 0.5f), {0.5f, 0.5f, 0.5f});
}

TEST(ColourMapTest, TemperatureRunsBlueToRed) {
  ExpectColour(MapColour(ColourScale::kTemperature, 0), {0, 0, 1});
  ExpectColour(MapColour(ColourScale::kTemperature, 0.5f), {0, 1, 0});  // hue 120
  ExpectColour(MapColour(ColourScale::kTemperature, 0.75f), {1, 1, 0});  // hue 60
  ExpectColour(MapColour(ColourScale::kTemperature, 1), {1, 0, 0});
  ExpectColour(MapColour(ColourScale::kTemperature, 7), {1, 0, 0});  // clamped
}

TEST(ColourMapTest, OpticalDensityIsGreyAndGasesGreenToRed) {
  ExpectColour(MapColour(ColourScale::kOpticalDensity, 0.25f), {0.75f, 0.75f, 0.75f});
  ExpectColour(MapColour(ColourScale::kGas, 0), {0, 1, 0});
  ExpectColour(MapColour(ColourScale::kGas, 0.5f), {1, 1, 0});
  ExpectColour(MapColour(ColourScale::kGas, 1), {1, 0, 0});
}

TEST(ColourMapTest, VisibilityIsRedShortGreenLong) {
  ExpectColour(MapColour(ColourScale::kVisibility, 0), {1, 0, 0});
  ExpectColour(MapColour(ColourScale::kVisibility, 1), {0, 1, 0});
}

TEST(ColourMapTest, ReversedRangeTurnsLowOxygenRed) {
  FieldScale o2;
  ASSERT_TRUE(DefaultFieldScale("o2", &o2));
  EXPECT_FLOAT_EQ(NormaliseToRange(21, o2.lo, o2.hi), 0.0f);
  EXPECT_FLOAT_EQ(NormaliseToRange(12, o2.lo, o2.hi), 1.0f);
  ExpectColour(MapColour(o2.scale, NormaliseToRange(12, o2.lo, o2.hi)), {1, 0, 0});
  FieldScale unknown;
  EXPECT_FALSE(DefaultFieldScale("humidity", &unknown));
}

TEST(ColourMapTest, NiceTicksAreRoundAndInside) {
  EXPECT_EQ(NiceTicks(0, 1000, 6), (std::vector<float>{0, 200, 400, 600, 800, 1000}));
  EXPECT_EQ(NiceTicks(21, 12, 6), (std::vector<float>{12, 14, 16, 18, 20}));
  EXPECT_EQ(NiceTicks(0, 2.3f, 6), (std::vector<float>{0, 0.5f, 1, 1.5f, 2}));
  EXPECT_TRUE(NiceTicks(5, 5, 6).empty());
}

TEST(ColourMapTest, ColourBarCarriesTitleSwatchesAndTickPositions) {
  FieldScale t;
  ASSERT_TRUE(DefaultFieldScale("temperature", &t));
  ColourBar bar = MakeColourBar("temperature", t, 5);
  EXPECT_EQ(bar.title, "temperature (°C)");
  ASSERT_EQ(bar.swatches.size(), 5u);
  ExpectColour(bar.swatches.front(), {0, 0, 1});
  ExpectColour(bar.swatches.back(), {1, 0, 0});
  ASSERT_EQ(bar.ticks.size(), 6u);
  EXPECT_EQ(bar.ticks[1].label, "200");
  EXPECT_FLOAT_EQ(bar.ticks[1].position, 0.2f);
}

}  // namespace
}  // namespace ts::render
