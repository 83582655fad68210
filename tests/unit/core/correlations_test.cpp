#include "ts/core/correlations.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts::core {
namespace {

// physics.md 4.8: rho0 1.2, c_p 1.0, T0 293.15 K; the tables carry five or six figures.
void ExpectRel(double actual, double expected, double rel = 2e-5) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * rel) << "expected " << expected;
}
// For table values given to four decimals.
void ExpectFourDecimals(double actual, double expected) { EXPECT_NEAR(actual, expected, 5e-5); }

TEST(CorrelationsTest, VectorL1) {
  auto m = MaxCeilingExcess(30000, 3, 1.5, 5);
  ExpectRel(m.w_star_m_s, 7.3087);
  ExpectFourDecimals(m.v_prime, 0.4105);
  ExpectRel(m.excess_k, 597.52);
}

TEST(CorrelationsTest, VectorL2) {
  auto m = MaxCeilingExcess(5000, 1, 1.0, 5);
  ExpectRel(m.w_star_m_s, 4.6042);
  ExpectFourDecimals(m.v_prime, 0.2172);
  ExpectRel(m.excess_k, 342.00);
}

TEST(CorrelationsTest, VectorL3IsCapped) {
  auto m = MaxCeilingExcess(100000, 3, 2, 5);
  ExpectFourDecimals(m.v_prime, 0.3024);
  ExpectRel(m.raw_excess_k, 1809.61);
  EXPECT_EQ(m.excess_k, 1350.0);
}

TEST(CorrelationsTest, VectorsL4AndL5ModelScale) {
  auto l4 = MaxCeilingExcess(20, 0.5, 0.1, 0.2);
  ExpectFourDecimals(l4.v_prime, 0.3175);
  ExpectRel(l4.excess_k, 1259.92);
  auto l5 = MaxCeilingExcess(20, 0.1, 0.1, 0.2);
  ExpectFourDecimals(l5.v_prime, 0.0635);
  ExpectRel(l5.raw_excess_k, 1885.13);
  EXPECT_EQ(l5.excess_k, 1350.0);
}

TEST(CorrelationsTest, VectorK1Kurioka) {
  ExpectFourDecimals(DimensionlessHrr(30000, 5), 0.4871);
  ExpectRel(KuriokaMaxCeilingExcess(30000, 3, 5), 575.04);
}

TEST(CorrelationsTest, VectorsC1ToC3CriticalVelocity) {
  ExpectRel(DimensionlessHrr(5000, 6), 0.05146, 1e-4);
  ExpectRel(CriticalVelocity(5000, 6), 2.3115);
  ExpectRel(DimensionlessHrr(30000, 6), 0.30877);
  ExpectRel(CriticalVelocity(30000, 6), 3.2990);
  ExpectRel(DimensionlessHrr(10, 0.25), 0.29043);
  ExpectFourDecimals(CriticalVelocity(10, 0.25), 0.6734);
}

TEST(CorrelationsTest, VectorsB1ToB3Backlayering) {
  ExpectRel(BacklayeringLength(30000, 6, 2), 55.551);
  ExpectRel(BacklayeringLength(30000, 6, 1), 132.491);
  ExpectRel(BacklayeringLength(5000, 6, 1), 93.006);
  EXPECT_EQ(BacklayeringLength(30000, 6, 4), 0.0);
}

TEST(CorrelationsTest, DecayMatchesTheSanityValues) {
  for (auto [x, expected] : {std::pair{10.0, 0.866}, {50.0, 0.536}, {100.0, 0.352}, {300.0, 0.136}})
    EXPECT_NEAR(CeilingDecay(x, 6), expected, 1e-3) << x;  // three decimals, a1 recalled as 0.55-0.57
}

TEST(CorrelationsTest, DesignFirePeaksAtQmaxAndHoldsItsEnergy) {
  const double k = 2.25 * 100000 / 60e6;
  const double t_max = std::log(3.0) / k;
  ExpectRel(t_max, 292.96);
  ExpectRel(DesignFireHrr(t_max, 100000, 60e6, 3), 100000, 1e-9);
  double energy = 0;
  for (double t = 0.5; t < 20000; t += 1.0) energy += DesignFireHrr(t, 100000, 60e6, 3);
  ExpectRel(energy, 60e6, 1e-4);
}

TEST(CorrelationsTest, SyntheticFireIsHotDownstreamUnderTheCeilingAndAmbientUpstream) {
  SyntheticFire fire;
  const double t = 600;
  EXPECT_GT(fire.TemperatureC({130, 0, 5.9}, t), fire.TemperatureC({130, 0, 0.5}, t));
  EXPECT_GT(fire.TemperatureC({130, 0, 5.9}, t), fire.TemperatureC({300, 0, 5.9}, t));
  EXPECT_NEAR(fire.TemperatureC({0, 0, 5.9}, t), 20.0, 1e-9);  // beyond the back-layer's reach
  EXPECT_TRUE(std::isfinite(fire.TemperatureC({100, 0, 3}, 0)));
}

}  // namespace
}  // namespace ts::core
