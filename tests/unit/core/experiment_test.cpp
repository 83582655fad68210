#include "ts/core/experiment.h"

#include <gtest/gtest.h>

namespace ts::core {
namespace {

TEST(ExperimentModelTest, NamesRoundTrip) {
  for (auto q : {Quantity::kTemperature, Quantity::kO2, Quantity::kCo2, Quantity::kCo, Quantity::kOpticalDensity,
                 Quantity::kExtinctionCoefficient, Quantity::kVelocity, Quantity::kHeatFlux})
    EXPECT_EQ(ParseQuantity(QuantityName(q)), q);
  EXPECT_EQ(ParseKind("gas_analyser"), SensorKind::kGasAnalyser);
  EXPECT_FALSE(ParseKind("barometer").has_value());
}

TEST(ExperimentModelTest, KindsMeasureOnlyTheirQuantities) {
  EXPECT_TRUE(KindMeasures(SensorKind::kThermocouple, Quantity::kTemperature));
  EXPECT_FALSE(KindMeasures(SensorKind::kThermocouple, Quantity::kCo));
  EXPECT_TRUE(KindMeasures(SensorKind::kSmokeMeter, Quantity::kExtinctionCoefficient));
}

TEST(ExperimentModelTest, TunnelContainsUsesCentrelineY) {
  Tunnel t{100, 8, 6, "rectangular"};
  EXPECT_TRUE(t.Contains({50, -4, 6}));
  EXPECT_FALSE(t.Contains({50, 4.1, 1}));
  EXPECT_FALSE(t.Contains({-0.1, 0, 1}));
}

}  // namespace
}  // namespace ts::core
