#include "ts/core/derivation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ts::core {
namespace {

void ExpectRel(double actual, double expected, double rel = 1e-4) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel) << "expected " << expected;
}

// physics.md 3.5: T0 = 20 degC, defaults of 3.3.
TEST(DerivationTest, VectorRise50) {
  auto a = DeriveFromTemperature(70, DerivationParams{});
  ExpectRel(a.o2_pct, 20.6047, 1e-6);
  ExpectRel(a.co2_pct, 0.3853);
  ExpectRel(a.co_ppm, 69.1, 1e-3);
}

TEST(DerivationTest, VectorRise100) {
  auto a = DeriveFromTemperature(120, DerivationParams{});
  ExpectRel(a.o2_pct, 20.2594, 1e-6);
  ExpectRel(a.co2_pct, 0.7306);
  ExpectRel(a.co_ppm, 138.1, 1e-3);
  ExpectRel(a.extinction_per_m, 0.94168, 1e-5);
  ExpectRel(a.optical_density_per_m, 0.40896, 2e-5);
  ExpectRel(LocalVisibility(a.extinction_per_m, 3, 30), 3.1858, 1e-4);
}

TEST(DerivationTest, VectorRise100WithHeatLoss) {
  DerivationParams p;
  p.heat_fraction = 0.7;
  auto a = DeriveFromTemperature(120, p);
  ExpectRel(a.o2_pct, 19.9634, 3e-6);  // the table has four decimals
  ExpectRel(a.extinction_per_m, 1.34525, 1e-5);
  ExpectRel(LocalVisibility(a.extinction_per_m, 3, 30), 2.2301, 1e-4);
}

TEST(DerivationTest, VectorRise300WithHeptane) {
  DerivationParams p;
  p.co2_per_o2 = 7.0 / 11.0;
  auto a = DeriveFromTemperature(320, p);
  ExpectRel(a.co2_pct, 1.3584);
  ExpectRel(DeriveFromTemperature(320, DerivationParams{}).extinction_per_m, 1.87248, 1e-5);
}

TEST(DerivationTest, AmbientAndColderAirIsClean) {
  for (double t : {20.0, 0.0, -15.0, std::numeric_limits<double>::quiet_NaN()}) {
    auto a = DeriveFromTemperature(t, DerivationParams{});
    EXPECT_DOUBLE_EQ(a.o2_pct, 20.95);
    EXPECT_DOUBLE_EQ(a.extinction_per_m, 0.0);
  }
}

TEST(DerivationTest, OxygenNeverGoesNegative) {
  auto a = DeriveFromTemperature(5000, DerivationParams{});
  EXPECT_GE(a.o2_pct, 0.0);
  EXPECT_TRUE(std::isfinite(a.co2_pct) && std::isfinite(a.extinction_per_m));
}

TEST(DerivationTest, CleanAirVisibilityIsCapped) {
  EXPECT_DOUBLE_EQ(LocalVisibility(0.0, 3, 30), 30.0);
  EXPECT_DOUBLE_EQ(LocalVisibility(std::numeric_limits<double>::quiet_NaN(), 3, 30), 30.0);
}

TEST(DerivationParamsTest, TableOverridesDefaultsAndRejectsUnknownKeys) {
  auto p = DerivationParams::FromTable({{"ambient_temperature_c", 11.1}, {"soot_yield", 0.05}});
  ASSERT_TRUE(p.ok());
  EXPECT_DOUBLE_EQ(p->ambient_temperature_c, 11.1);
  EXPECT_DOUBLE_EQ(p->soot_yield, 0.05);
  auto bad = DerivationParams::FromTable({{"flux_capacitor", 1.0}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("flux_capacitor"), std::string::npos);
  EXPECT_FALSE(DerivationParams::FromTable({{"heat_fraction", 0.0}}).ok());
}

}  // namespace
}  // namespace ts::core
