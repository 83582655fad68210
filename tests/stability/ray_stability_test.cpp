#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.h"
#include "ts/core/queries.h"

namespace ts::core {
namespace {

class RayStabilityTest : public ::testing::Test {
 protected:
  Result<VisibilityAnswer> Look(Vec3 from, Vec3 dir, float hot = 300.0f) {
    e_ = stability::Tunnel(hot);
    model_ = *FieldModel::Create(e_);
    return QueryVisibility(*model_, 60, from, dir);
  }
  static void ExpectFinite(const VisibilityAnswer& a) {
    EXPECT_TRUE(std::isfinite(a.ray.distance_m) && std::isfinite(a.ray.optical_depth));
    EXPECT_TRUE(std::isfinite(a.ray.end.x) && std::isfinite(a.ray.end.y) && std::isfinite(a.ray.end.z));
  }
  Experiment e_;
  std::optional<FieldModel> model_;
};

TEST_F(RayStabilityTest, AlongEachAxisBothWays) {
  for (Vec3 d : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
    auto a = Look({100, 0, 1.6}, d);
    ASSERT_TRUE(a.ok()) << a.status().ToString();
    ExpectFinite(*a);
    EXPECT_GE(a->ray.distance_m, 0);
  }
}

TEST_F(RayStabilityTest, StartingOnACellFace) {
  auto a = Look({100, 0, 3.0}, {1, 0, 0});  // x = 100 and z = 3 are grid planes of the sensor piles
  ASSERT_TRUE(a.ok());
  ExpectFinite(*a);
}

TEST_F(RayStabilityTest, StartingOnAWallLookingOutIsZero) {
  auto a = Look({100, 4, 1.6}, {0, 1, 0});
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->ray.distance_m, 0);
  EXPECT_EQ(a->ray.reason, RayEnd::kWall);
}

TEST_F(RayStabilityTest, StartingOutsideTheTunnelIsRefused) {
  EXPECT_FALSE(Look({-1, 0, 1.6}, {1, 0, 0}).ok());
  EXPECT_FALSE(Look({100, 0, 7}, {1, 0, 0}).ok());
}

TEST_F(RayStabilityTest, AZeroDirectionIsRefused) { EXPECT_FALSE(Look({100, 0, 1.6}, {0, 0, 0}).ok()); }

TEST_F(RayStabilityTest, CleanAirEndsAtTheWallOrTheCap) {
  auto across = Look({100, 0, 1.6}, {0, 1, 0}, 20.0f);
  EXPECT_EQ(across->ray.reason, RayEnd::kWall);
  EXPECT_NEAR(across->ray.distance_m, 4.0, 1e-9);
  auto along = Look({100, 0, 1.6}, {1, 0, 0}, 20.0f);
  EXPECT_EQ(along->ray.reason, RayEnd::kCap);
  EXPECT_NEAR(along->ray.distance_m, 30.0, 1e-9);
}

TEST_F(RayStabilityTest, OpaqueSmokeEndsAtOnce) {
  auto a = Look({100, 0, 5.5}, {1, 0, 0}, 1400.0f);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->ray.reason, RayEnd::kThreshold);
  EXPECT_LT(a->ray.distance_m, 3.0);
  ExpectFinite(*a);
}

}  // namespace
}  // namespace ts::core
