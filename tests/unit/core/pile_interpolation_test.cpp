#include "ts/core/pile_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ts::core {
namespace {

double Linear(double x, double z) { return 20.0 + 3.0 * x - 7.5 * z; }

// Piles at x = 0, 4, 10 with sensors at z = 0.5, 1, 2, 3 on the centreline.
std::vector<PointSample> LinearPiles() {
  std::vector<PointSample> out;
  for (double x : {0.0, 4.0, 10.0})
    for (double z : {0.5, 1.0, 2.0, 3.0}) out.push_back({{x, 0.0, z}, Linear(x, z)});
  return out;
}

TEST(PileInterpolatorTest, ExactOnAFieldLinearInXAndZ) {
  auto samples = LinearPiles();
  PileInterpolator pile(samples);
  EXPECT_EQ(pile.pile_count(), 3u);
  for (double x : {0.0, 1.3, 4.0, 7.7, 10.0})
    for (double z : {0.5, 0.9, 1.6, 2.999})
      EXPECT_NEAR(*pile.At({x, 0.7, z}), Linear(x, z), 1e-9) << x << "," << z;
}

TEST(PileInterpolatorTest, ExactWithAMiddleSensorDroppedOut) {
  auto samples = LinearPiles();
  samples[5].value = std::numeric_limits<double>::quiet_NaN();  // x = 4, z = 1
  PileInterpolator pile(samples);
  EXPECT_NEAR(*pile.At({4.0, 0.0, 1.0}), Linear(4.0, 1.0), 1e-9);
  EXPECT_NEAR(*pile.At({6.0, 0.0, 1.5}), Linear(6.0, 1.5), 1e-9);
}

TEST(PileInterpolatorTest, ClampsBeyondTheOuterPilesAndSensors) {
  auto samples = LinearPiles();
  PileInterpolator pile(samples);
  EXPECT_NEAR(*pile.At({-5.0, 0.0, 1.0}), Linear(0.0, 1.0), 1e-9);
  EXPECT_NEAR(*pile.At({20.0, 0.0, 1.0}), Linear(10.0, 1.0), 1e-9);
  EXPECT_NEAR(*pile.At({4.0, 0.0, 0.0}), Linear(4.0, 0.5), 1e-9);
  EXPECT_NEAR(*pile.At({4.0, 0.0, 9.0}), Linear(4.0, 3.0), 1e-9);
}

TEST(PileInterpolatorTest, NoSamplesGivesNothing) {
  PileInterpolator pile(std::vector<PointSample>{});
  EXPECT_FALSE(pile.At({1, 0, 1}).has_value());
}

TEST(PileInterpolatorTest, EvaluateFillsTheGridXOutermost) {
  auto samples = LinearPiles();
  PileInterpolator pile(samples);
  GridSpec grid = GridSpec::Spanning({0, -1, 0.5}, {10, 1, 3}, 6, 2, 3);
  ScalarField f = pile.Evaluate(grid);
  ASSERT_EQ(f.values.size(), 36u);
  EXPECT_NEAR(f.values[grid.Index(5, 1, 2)], Linear(10.0, 3.0), 1e-4);
  EXPECT_NEAR(f.values[grid.Index(2, 0, 1)], Linear(4.0, 1.75), 1e-4);
}

TEST(SamplesAtTest, LeavesOutSensorsOfOtherQuantitiesAndDeadSensors) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Sensor> sensors{
      {"A", SensorKind::kThermocouple, Quantity::kTemperature, {1, 0, 1}, {{0, 10}, {20, 30}}},
      {"B", SensorKind::kThermocouple, Quantity::kTemperature, {2, 0, 1}, {{0, 10}, {nan, nan}}},
      {"C", SensorKind::kGasAnalyser, Quantity::kCo, {3, 0, 1}, {{0, 10}, {5, 6}}},
  };
  auto samples = SamplesAt(sensors, Quantity::kTemperature, 5.0);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_DOUBLE_EQ(samples[0].value, 25.0);
}

}  // namespace
}  // namespace ts::core
