#include "ts/core/route_dose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts::core {
namespace {

std::vector<Waypoint> Line(double length) { return {{{0, 0, 1.6}, {}}, {{length, 0, 1.6}, {}}}; }

Conditions Constant(double co, double co2, double o2, double t) { return {t, o2, co, co2, 0, 30}; }

TEST(PlanWalkTest, WalksAtSpeedInBoundedSubSteps) {
  auto route = Line(100);
  auto walk = PlanWalk({route, 1.25, 60.0, 1.0, 0.5});
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk->size(), 201u);  // 100 m in 0.5 m steps
  EXPECT_DOUBLE_EQ(walk->front().time_s, 60.0);
  EXPECT_DOUBLE_EQ(walk->back().time_s, 60.0 + 80.0);
  EXPECT_DOUBLE_EQ(walk->back().position.x, 100.0);
}

TEST(PlanWalkTest, UsesTheRoutesOwnTimesWithoutASpeed) {
  std::vector<Waypoint> route{{{0, 0, 1}, 10.0}, {{1, 0, 1}, 40.0}};
  auto walk = PlanWalk({route, std::nullopt, 0, 1.0, 0.5});
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk->size(), 31u);  // 30 s at <= 1 s
}

TEST(PlanWalkTest, RefusesBadRoutes) {
  std::vector<Waypoint> none;
  EXPECT_FALSE(PlanWalk({none, 1.0}).ok());
  auto route = Line(10);
  EXPECT_FALSE(PlanWalk({route, 0.0}).ok());
  EXPECT_FALSE(PlanWalk({route, std::nullopt}).ok());  // no times, no speed
  std::vector<Waypoint> backwards{{{0, 0, 1}, 10.0}, {{1, 0, 1}, 5.0}};
  EXPECT_FALSE(PlanWalk({backwards, std::nullopt}).ok());
  auto huge = Line(1e9);
  EXPECT_EQ(PlanWalk({huge, 1.0}).status().code(), StatusCode::kResourceExhausted);
}

TEST(PlanWalkTest, OnePointAndRevisitsAreHarmless) {
  std::vector<Waypoint> one{{{5, 0, 1}, {}}};
  auto walk = PlanWalk({one, 1.0, 3.0});
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk->size(), 1u);
  std::vector<Waypoint> again{{{5, 0, 1}, {}}, {{5, 0, 1}, {}}, {{6, 0, 1}, {}}};
  EXPECT_EQ(PlanWalk({again, 1.0})->size(), 3u);
}

TEST(IntegrateDoseTest, ConstantExposureIsRateTimesTime) {
  auto route = Line(90);
  auto walk = PlanWalk({route, 1.5, 0});  // 60 s
  auto dose = IntegrateDose(*walk, [](double, const Vec3&) { return Constant(2000, 3, 17, 60); }, DoseOptions{});
  const DoseRates r = RatesPerMinute({2000, 3, 17, 60}, DoseOptions{});
  EXPECT_NEAR(dose.total.gas, r.gas * 1.0, 1e-12);
  EXPECT_NEAR(dose.total.heat, r.heat * 1.0, 1e-12);
  EXPECT_FALSE(dose.fed_0_3.has_value());
}

TEST(IntegrateDoseTest, ReportsWhereTheDoseReachesTheLevels) {
  auto route = Line(600);
  auto walk = PlanWalk({route, 1.0, 0});  // 10 min
  auto dose = IntegrateDose(*walk, [](double, const Vec3&) { return Constant(5000, 10, 10, 200); }, DoseOptions{});
  ASSERT_TRUE(dose.fed_0_3 && dose.fed_1);
  const double rate = RatesPerMinute({5000, 10, 10, 200}, DoseOptions{}).gas;
  EXPECT_NEAR(dose.fed_1->time_s, 60.0 / rate, 1e-6);
  EXPECT_NEAR(dose.fed_1->position.x, 60.0 / rate, 1e-6);
  EXPECT_NEAR(dose.fed_0_3->time_s, 0.3 * 60.0 / rate, 1e-6);
}

TEST(IntegrateDoseTest, SeedRuleReproducesVectorF7) {
  std::vector<TimedPoint> samples{{0, {}}, {60, {}}, {120, {}}, {180, {}}};
  auto conditions = [](double t, const Vec3&) {
    if (t < 30) return Constant(0, 0.04, 20.9, 20);
    if (t < 90) return Constant(1000, 1.0, 19.5, 40);
    return Constant(2000, 3.0, 17.0, 60);
  };
  EXPECT_NEAR(IntegrateDose(samples, conditions, {}, DoseRule::kSeedSamples).total.fed(), 0.317945, 2e-6);
  EXPECT_NEAR(IntegrateDose(samples, conditions, {}, DoseRule::kTrapezoid).total.gas, 0.249922, 2e-6);
}

TEST(IntegrateDoseTest, ModelScaleTimeMultipliesTheDose) {
  auto route = Line(60);
  auto walk = PlanWalk({route, 1.0, 0});
  auto c = [](double, const Vec3&) { return Constant(1000, 0, 20.9, 20); };
  const double full = IntegrateDose(*walk, c, {}).total.gas;
  EXPECT_NEAR(IntegrateDose(*walk, c, {}, DoseRule::kTrapezoid, std::sqrt(20.0)).total.gas, full * std::sqrt(20.0),
              1e-12);
}

}  // namespace
}  // namespace ts::core
