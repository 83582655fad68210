#include "ts/core/query_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ts/core/query_names.h"

namespace ts::core {
namespace {

const Tunnel kTunnel{100, 10, 5, "rectangular"};

TEST(QueryChecksTest, APointOutsideTheTunnelIsNamedWithItsField) {
  const Status s = CheckInside(kTunnel, {120, 0, 1}, kPointToleranceM, "point 2", "points");
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "point 2 (120, 0, 1) is outside the tunnel");
  EXPECT_EQ(s.field(), "points");
  EXPECT_TRUE(CheckInside(kTunnel, {100 + 1e-7, 5, 0}, kPointToleranceM, "point 1", "points").ok());
}

TEST(QueryChecksTest, ADirectionMustBeFiniteNonZeroAndOfFiniteLength) {
  EXPECT_EQ(CheckDirection({0, 0, 0}).field(), "direction");
  EXPECT_FALSE(CheckDirection({NAN, 1, 0}).ok());
  EXPECT_FALSE(CheckDirection({1e200, 1e200, 0}).ok());  // finite components, infinite length
  EXPECT_TRUE(CheckDirection({0, 0, -2}).ok());
}

TEST(QueryChecksTest, ARouteWithoutSpeedNeedsATimeOnEveryWaypoint) {
  const std::vector<Waypoint> route{{{1, 0, 1}, 0.0}, {{2, 0, 1}, std::nullopt}};
  const Status s = CheckRoute(kTunnel, route, std::nullopt);
  EXPECT_EQ(s.message(), "waypoint 2 has no time_s and the request no speed_m_s");
  EXPECT_EQ(s.field(), "waypoints");
  EXPECT_TRUE(CheckRoute(kTunnel, route, 1.2).ok());
  EXPECT_EQ(CheckRoute(kTunnel, route, -1.0).field(), "speed_m_s");
  EXPECT_EQ(CheckRoute(kTunnel, {}, 1.2).message(), "the route has no waypoints");
}

TEST(QueryChecksTest, ASweepOfTooManyDeparturesIsRefusedOnEvery) {
  EXPECT_TRUE(CheckSweepTimes(0, 9999, 1).ok());  // 10,000 departures, the limit
  const Status s = CheckSweepTimes(0, 10000, 1);
  EXPECT_EQ(s.code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(s.field(), "every_s");
  EXPECT_EQ(CheckSweepTimes(10, 0, 1).field(), "to_s");
  EXPECT_EQ(CheckSweepTimes(0, 10, 0).field(), "every_s");
}

TEST(QueryNamesTest, EveryNameReadsBackToItsValue) {
  for (const auto& c : kActivityNames)
    EXPECT_EQ(ChoiceName(kActivityNames, *ParseChoice(kActivityNames, c.name)), c.name);
  EXPECT_FALSE(ParseChoice(kDoseModeNames, "smokeview").has_value());
  EXPECT_EQ(ChoiceList(kActivityNames, " or "), "rest, light or heavy");
}

}  // namespace
}  // namespace ts::core
