#include "ts/core/dose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ts::core {
namespace {

// physics.md 1.7 tables carry six significant figures.
void ExpectRel(double actual, double expected, double rel = 2e-5) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel + 1e-15) << "expected " << expected;
}

DoseRates Seed(double co, double co2, double o2, double t) {
  return RatesPerMinute({co, co2, o2, t}, DoseOptions{});
}
DoseRates Fds(double co, double co2, double o2, double t) {
  return RatesPerMinute({co, co2, o2, t}, DoseOptions{DoseMode::kFds});
}

TEST(DoseRatesTest, VectorF1Ambient) {
  auto r = Seed(0, 0.04, 20.9, 20);
  ExpectRel(r.gas, 2.94568e-4);
  ExpectRel(r.co2, 2.1516e-3);
  ExpectRel(r.heat, 5.30313e-4);
  EXPECT_EQ(Fds(0, 0.04, 20.9, 20).gas, 0.0);
}

TEST(DoseRatesTest, VectorF2COOnly) {
  ExpectRel(Seed(1000, 0, 20.9, 20).gas, 0.0371959);
  ExpectRel(Fds(1000, 0, 20.9, 20).gas, 0.0354458);
}

TEST(DoseRatesTest, VectorF3Moderate) {
  auto r = Seed(2000, 3, 17, 60);
  ExpectRel(r.gas, 0.136341);
  ExpectRel(r.co2, 9.9957e-3);
  ExpectRel(r.heat, 0.02222, 2e-4);
  ExpectRel(Fds(2000, 3, 17, 60).gas, 0.136349);
}

TEST(DoseRatesTest, VectorF4HypoxicHot) {
  auto r = Seed(500, 5, 15, 100);
  ExpectRel(r.gas, 0.0537282);
  ExpectRel(r.co2, 0.0282179);
  ExpectRel(r.heat, 0.126191);
  ExpectRel(Fds(500, 5, 15, 100).gas / 60.0, 8.95518e-4);
}

TEST(DoseRatesTest, VectorF5Severe) {
  auto r = Seed(5000, 10, 10, 200);
  ExpectRel(r.gas, 1.41714);
  ExpectRel(r.co2, 0.377834);
  ExpectRel(r.heat, 1.33209);
  ExpectRel(Fds(5000, 10, 10, 200).gas, 1.41722);
}

TEST(DoseRatesTest, VectorF6BadInputsAreClamped) {
  auto r = Seed(-5, 0, 21.3, -3);
  ExpectRel(r.gas, 2.94568e-4);
  ExpectRel(r.co2, 2.1074e-3);
  EXPECT_EQ(r.heat, 0.0);
  EXPECT_EQ(Fds(-5, 0, 21.3, -3).gas, 0.0);
}

TEST(DoseRatesTest, NaNInputsNeverEscape) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto r = Seed(nan, nan, nan, nan);
  EXPECT_TRUE(std::isfinite(r.gas) && std::isfinite(r.co2) && std::isfinite(r.heat));
}

TEST(DoseAccumulatorTest, VectorF7RightEndpointAndTrapezoid) {
  const DoseRates r1 = Seed(0, 0.04, 20.9, 20), r2 = Seed(1000, 1, 19.5, 40), r3 = Seed(2000, 3, 17, 60);
  DoseAccumulator seed, trapezoid;
  for (const auto& r : {r2, r3, r3}) seed.AddConstant(r, 1.0);
  ExpectRel(seed.totals().gas, 0.317945);
  ExpectRel(seed.totals().co2, 0.023532, 5e-5);
  ExpectRel(seed.totals().heat, 0.050038, 5e-5);
  EXPECT_EQ(seed.totals().governing(), DoseFactor::kGas);
  trapezoid.AddTrapezoid(r1, r2, 1.0);
  trapezoid.AddTrapezoid(r2, r3, 1.0);
  trapezoid.AddTrapezoid(r3, r3, 1.0);
  ExpectRel(trapezoid.totals().gas, 0.249922);
}

TEST(DoseAccumulatorTest, AMillionTinyStepsEqualOneLargeStep) {
  const DoseRates r = Seed(2000, 3, 17, 60);
  DoseAccumulator tiny, one;
  for (int i = 0; i < 1'000'000; ++i) tiny.AddConstant(r, 1e-5);
  one.AddConstant(r, 10.0);
  EXPECT_NEAR(tiny.totals().gas, one.totals().gas, 1e-12 * one.totals().gas);
}

TEST(DoseAccumulatorTest, ConstantExposureIsRateTimesTime) {
  const DoseRates r = Seed(500, 5, 15, 100);
  DoseAccumulator acc;
  acc.AddTrapezoid(r, r, 7.5);
  EXPECT_DOUBLE_EQ(acc.totals().heat, r.heat * 7.5);
  EXPECT_EQ(acc.totals().governing(), DoseFactor::kHeat);
}

}  // namespace
}  // namespace ts::core
