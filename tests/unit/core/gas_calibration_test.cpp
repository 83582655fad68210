#include "ts/core/gas_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace ts::core {
namespace {

const FitRules kRules{1.0, 1.0};

CorrelationFit Fit(MeasuredQuantity q, const std::vector<TrendSample>& s, Correlation prior = {}) {
  return FitCorrelation(q, s, prior, kRules);
}

TEST(GasCalibrationTest, DefaultSlopesAreThoseOfTheDerivation) {
  const DerivationParams p;
  // physics.md 3.5 at dT = 100 K: O2 20.2594 %, CO2 0.7306 %, CO 138.1 ppm, K 0.94168 1/m.
  EXPECT_NEAR(DefaultCorrelation(MeasuredQuantity::kO2, p).Value(100, 0), 20.2594, 1e-4);
  EXPECT_NEAR(DefaultCorrelation(MeasuredQuantity::kCo2, p).Value(100, 0), 0.7306, 1e-4);
  EXPECT_NEAR(DefaultCorrelation(MeasuredQuantity::kCo, p).Value(100, 0), 138.1, 0.1);
  const double basis = CorrelationBasis(MeasuredQuantity::kSmoke, 120, p);
  EXPECT_NEAR(DefaultCorrelation(MeasuredQuantity::kSmoke, p).Value(basis, 0), 0.94168, 1e-4);
}

TEST(GasCalibrationTest, AProportionalFieldIsFittedExactly) {
  auto f = Fit(MeasuredQuantity::kCo, {{10, 0, 250}, {50, 20, 1250}, {200, 40, 5000}, {80, 40, 2000}});
  EXPECT_TRUE(f.slope_fitted);
  EXPECT_NEAR(f.correlation.slope, 25, 1e-9);
  EXPECT_NEAR(f.correlation.along_x, 0, 1e-9);
  EXPECT_NEAR(f.rms_residual, 0, 1e-9);
}

TEST(GasCalibrationTest, AFieldLinearInXIsFittedExactly) {
  auto f = Fit(MeasuredQuantity::kCo, {{10, 0, 500}, {50, 20, 1100}, {200, 40, 1700}, {80, 40, 1700}});
  EXPECT_NEAR(f.correlation.slope, 0, 1e-9);
  EXPECT_NEAR(f.correlation.along_x, 30, 1e-9);
  EXPECT_NEAR(f.correlation.Value(0, 100), 3500, 1e-6);
}

TEST(GasCalibrationTest, OneAnalyserKeepsThePriorSlopeAndMatchesItsReading) {
  const Correlation prior{0, 2.0, 0, 0};
  auto f = Fit(MeasuredQuantity::kCo, {{50, 30, 400}}, prior);
  EXPECT_FALSE(f.slope_fitted);
  EXPECT_FALSE(f.along_x_fitted);
  EXPECT_EQ(f.samples, 1u);
  EXPECT_DOUBLE_EQ(f.correlation.slope, 2.0);
  EXPECT_NEAR(f.correlation.Value(50, 30), 400, 1e-9);
}

TEST(GasCalibrationTest, ARiseOfZeroEverywhereLeavesTheSlopeUndetermined) {
  const Correlation prior{0, 2.0, 0, 0};
  auto f = Fit(MeasuredQuantity::kCo, {{0, 10, 30}, {0, 30, 30}, {0, 50, 30}}, prior);
  EXPECT_FALSE(f.slope_fitted);
  EXPECT_DOUBLE_EQ(f.correlation.slope, 2.0);
  EXPECT_NEAR(f.correlation.Value(0, 70), 30, 1e-9);
}

TEST(GasCalibrationTest, ANegativeSlopeIsClampedAndSaidSo) {
  // CO falling as the temperature rises: unphysical, so no temperature dependence is kept.
  auto f = Fit(MeasuredQuantity::kCo, {{10, 0, 900}, {100, 0, 100}, {50, 0, 500}});
  EXPECT_TRUE(f.slope_clamped);
  EXPECT_FALSE(f.slope_fitted);
  EXPECT_DOUBLE_EQ(f.correlation.slope, 0);
  EXPECT_NEAR(f.correlation.intercept, 500, 1e-9);
}

TEST(GasCalibrationTest, OxygenFallsWithTheRiseAndARisingFitIsClamped) {
  auto ok = Fit(MeasuredQuantity::kO2, {{0, 0, 20.95}, {100, 0, 18.95}});
  EXPECT_FALSE(ok.slope_clamped);
  EXPECT_NEAR(ok.correlation.slope, -0.02, 1e-12);
  auto bad = Fit(MeasuredQuantity::kO2, {{0, 0, 18}, {100, 0, 20}});
  EXPECT_TRUE(bad.slope_clamped);
}

TEST(GasCalibrationTest, NonFiniteSamplesAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto f = Fit(MeasuredQuantity::kCo, {{10, 0, 250}, {nan, 0, 1}, {20, inf, 3}, {30, 0, inf}, {40, 0, 1000}});
  EXPECT_EQ(f.samples, 2u);
  EXPECT_NEAR(f.correlation.slope, 25, 1e-9);
  EXPECT_TRUE(std::isfinite(f.correlation.intercept));
}

TEST(GasCalibrationTest, NoFiniteSampleReturnsThePrior) {
  const Correlation prior{20.95, -0.07, 0, 0};
  auto f = Fit(MeasuredQuantity::kO2, {}, prior);
  EXPECT_EQ(f.samples, 0u);
  EXPECT_DOUBLE_EQ(f.correlation.slope, -0.07);
  EXPECT_DOUBLE_EQ(f.correlation.intercept, 20.95);
}

TEST(GasCalibrationTest, ARiseCollinearWithXKeepsThePriorSlope) {
  // Two stations whose sensors all see their station's rise: rise and x cannot be told apart.
  const Correlation prior{0, 25, 0, 0};
  auto f = Fit(MeasuredQuantity::kCo, {{10, 0, 250}, {10, 0, 250}, {50, 40, 1250}, {50, 40, 1250}}, prior);
  EXPECT_FALSE(f.slope_fitted);
  EXPECT_TRUE(f.along_x_fitted);
  EXPECT_DOUBLE_EQ(f.correlation.slope, 25);
  EXPECT_NEAR(f.correlation.along_x, 0, 1e-9);
}

TEST(GasCalibrationTest, TheBasisIsZeroAtAmbientAndForNaN) {
  const DerivationParams p;
  EXPECT_EQ(CorrelationBasis(MeasuredQuantity::kCo, 15, p), 0);
  EXPECT_EQ(CorrelationBasis(MeasuredQuantity::kCo, std::numeric_limits<double>::quiet_NaN(), p), 0);
  EXPECT_NEAR(CorrelationBasis(MeasuredQuantity::kSmoke, 120, p), 100 / 393.15, 1e-12);
}

}  // namespace
}  // namespace ts::core
