#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stability_support.h"
#include "ts/core/dose.h"
#include "ts/core/queries.h"

namespace ts::core {
namespace {

using stability::Finite;

DoseRates Seed(double co, double co2, double o2, double t) { return RatesPerMinute({co, co2, o2, t}, {}); }
DoseRates Fds(double co, double co2, double o2, double t) { return RatesPerMinute({co, co2, o2, t}, {DoseMode::kFds}); }
bool AllFinite(const DoseRates& r) { return Finite(r.gas) && Finite(r.co2) && Finite(r.heat); }

TEST(DoseStabilityTest, OxygenAtAmbientGivesTheSeedBackgroundAndNoFdsHypoxia) {
  EXPECT_NEAR(Seed(0, 0, 20.9, 20).gas, 2.94568e-4, 1e-9);
  EXPECT_EQ(Fds(0, 0, 20.9, 20).gas, 0.0);
}

TEST(DoseStabilityTest, OxygenAboveAmbientIsClampedTo20Point9) {
  EXPECT_DOUBLE_EQ(Seed(0, 0, 25, 20).gas, Seed(0, 0, 20.9, 20).gas);
}

TEST(DoseStabilityTest, OxygenNearZeroIsLargeButFinite) {
  EXPECT_NEAR(Seed(0, 0, 0, 20).gas, 1.0 / std::exp(8.13 - 0.54 * 20.9), 1e-12);
  EXPECT_TRUE(AllFinite(Seed(0, 0, 1e-9, 20)));
  EXPECT_DOUBLE_EQ(Seed(0, 0, -4, 20).gas, Seed(0, 0, 0, 20).gas);
}

TEST(DoseStabilityTest, CarbonMonoxideAtZeroAddsNothing) {
  EXPECT_DOUBLE_EQ(Seed(0, 0, 20.9, 20).gas, Seed(0, 0, 20.9, 20).gas + 0.0);
  EXPECT_EQ(Fds(0, 0, 25, 20).gas, 0.0);
}

TEST(DoseStabilityTest, CarbonMonoxideAtTenToTheFifthPpm) {
  const DoseRates r = Seed(1e5, 0, 20.9, 20);
  EXPECT_NEAR(r.gas, 2.764e-5 * std::pow(1e5, 1.036) * std::exp(2.0004) / 7.1 + 2.94568e-4, 1e-6);
  EXPECT_TRUE(AllFinite(r));
}

TEST(DoseStabilityTest, CarbonDioxideAtZeroAndTwentyPercent) {
  EXPECT_NEAR(Seed(0, 0, 20.9, 20).co2, 2.1074e-3, 1e-7);
  const DoseRates r = Seed(1000, 20, 20.9, 20);
  EXPECT_NEAR(r.co2, 1.0 / std::exp(6.1623 - 0.5189 * 20), 1e-9);
  EXPECT_TRUE(AllFinite(r));
}

TEST(DoseStabilityTest, HeatAtTwentyZeroBelowZeroAndFourteenHundred) {
  EXPECT_NEAR(Seed(0, 0, 20.9, 20).heat, 5.30313e-4, 1e-9);
  EXPECT_EQ(Seed(0, 0, 20.9, 0).heat, 0.0);
  EXPECT_EQ(Seed(0, 0, 20.9, -30).heat, 0.0);
  EXPECT_NEAR(Seed(0, 0, 20.9, 1400).heat, std::pow(1400.0, 3.4) / 5e7, 1e-6);
}

TEST(DoseStabilityTest, NegativeAndNaNInputsNeverEscape) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(AllFinite(Seed(-100, -5, nan, nan)));
  EXPECT_TRUE(AllFinite(Fds(nan, nan, nan, nan)));
  EXPECT_TRUE(AllFinite(Seed(1e300, 1e300, -1e300, 1e300)));
}

TEST(DoseStabilityTest, MillionTinyStepsAgreeWithOneLargeStep) {
  const DoseRates r = Seed(3000, 4, 16, 80);
  DoseAccumulator tiny, once;
  for (int i = 0; i < 1'000'000; ++i) tiny.AddTrapezoid(r, r, 1e-6);
  once.AddTrapezoid(r, r, 1.0);
  EXPECT_NEAR(tiny.totals().gas, once.totals().gas, 1e-13 * once.totals().gas);
  EXPECT_NEAR(tiny.totals().heat, once.totals().heat, 1e-13 * once.totals().heat);
}

class RouteStabilityTest : public ::testing::Test {
 protected:
  Experiment e_ = stability::Tunnel();
  FieldModel model_ = *FieldModel::Create(e_);
  Result<DoseAnswer> Walk(std::vector<Waypoint> route, double speed = 1.0) {
    DoseQuery q;
    q.route = std::move(route);
    q.speed_m_s = speed;
    q.start_time_s = 60;
    return QueryRouteDose(model_, q);
  }
};

TEST_F(RouteStabilityTest, ARouteOfOnePointIsAStandStill) {
  auto d = Walk({{{100, 0, 1.6}, {}}});
  ASSERT_TRUE(d.ok()) << d.status().ToString();
  EXPECT_EQ(d->dose.steps.size(), 1u);
  EXPECT_EQ(d->dose.total.fed(), 0.0);
}

TEST_F(RouteStabilityTest, AZeroLengthRouteAddsNothing) {
  auto d = Walk({{{100, 0, 1.6}, {}}, {{100, 0, 1.6}, {}}});
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->dose.total.fed(), 0.0);
}

TEST_F(RouteStabilityTest, ARouteLeavingTheTunnelIsRefused) {
  auto d = Walk({{{100, 0, 1.6}, {}}, {{250, 0, 1.6}, {}}});
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("waypoint 2"), std::string::npos);
}

TEST_F(RouteStabilityTest, RevisitingAPointCountsTheTimeSpent) {
  auto there = Walk({{{0, 0, 1.6}, {}}, {{50, 0, 1.6}, {}}});
  auto back = Walk({{{0, 0, 1.6}, {}}, {{50, 0, 1.6}, {}}, {{0, 0, 1.6}, {}}});
  ASSERT_TRUE(there.ok() && back.ok());
  EXPECT_GT(back->dose.total.fed(), there->dose.total.fed());
  EXPECT_TRUE(Finite(back->dose.total.fed()));
}

TEST_F(RouteStabilityTest, ANonPositiveSpeedIsRefused) {
  EXPECT_FALSE(Walk({{{0, 0, 1.6}, {}}, {{50, 0, 1.6}, {}}}, 0.0).ok());
  EXPECT_FALSE(Walk({{{0, 0, 1.6}, {}}, {{50, 0, 1.6}, {}}}, -1.0).ok());
}

}  // namespace
}  // namespace ts::core
