// The graded tunnel mesh's rings: fine near the camera, coarser with distance, fixed in the world.
#include "ts/render/tunnel_grading.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace ts::render {
namespace {

constexpr RingGrading kMetre{.finest_m = 1.0f, .growth = 0.1f};

TEST(TunnelGradingTest, RingsRunFromPortalToPortalAscending) {
  const std::vector<float> rings = GradedRings(853.4f, 600.0f, kMetre);
  ASSERT_GE(rings.size(), 2u);
  EXPECT_EQ(rings.front(), 0.0f);
  EXPECT_EQ(rings.back(), 853.4f);
  for (std::size_t i = 1; i < rings.size(); ++i) EXPECT_LT(rings[i - 1], rings[i]) << i;
}

TEST(TunnelGradingTest, StepsAreFinestNearTheCameraAndGrowWithDistance) {
  const float camera = 600.0f;
  const std::vector<float> rings = GradedRings(853.4f, camera, kMetre);
  for (std::size_t i = 1; i < rings.size(); ++i) {
    const float step = rings[i] - rings[i - 1];
    const float nearest = std::min(std::abs(rings[i] - camera), std::abs(rings[i - 1] - camera));
    const bool spans_camera = rings[i - 1] <= camera && camera <= rings[i];
    EXPECT_LE(step, std::max(1.0f, 0.1f * (spans_camera ? 0.0f : nearest)) + 1e-3f) << rings[i - 1];
  }
  // Logarithmic in the length: a few hundred rings, not one a metre.
  EXPECT_LT(rings.size(), 200u);
  EXPECT_GT(rings.size(), 40u);
}

TEST(TunnelGradingTest, RingsStayPutWhenTheCameraMovesALittle) {
  const std::vector<float> before = GradedRings(853.4f, 600.0f, kMetre);
  const std::vector<float> after = GradedRings(853.4f, 600.4f, kMetre);
  // Every ring within 10 m of the camera is on the metre grid either way, and those far away are
  // the same rings.
  for (float x : after) {
    if (std::abs(x - 600.0f) < 10.0f) {
      EXPECT_FLOAT_EQ(x, std::round(x)) << x;
    }
  }
  std::size_t shared = 0;
  for (float x : after) shared += static_cast<std::size_t>(std::count(before.begin(), before.end(), x));
  EXPECT_GE(shared, after.size() - 4);
}

TEST(TunnelGradingTest, ACameraOutsideGradesFromTheNearerPortal) {
  EXPECT_EQ(GradedRings(100.0f, -50.0f, kMetre), GradedRings(100.0f, 0.0f, kMetre));
  EXPECT_EQ(GradedRings(100.0f, 1e9f, kMetre), GradedRings(100.0f, 100.0f, kMetre));
}

TEST(TunnelGradingTest, ModelScaleGradesInCentimetres) {
  const RingGrading model = TunnelRingGrading(0.3f, 0.25f);
  EXPECT_FLOAT_EQ(model.finest_m, 0.25f / 8);
  const std::vector<float> rings = GradedRings(10.0f, 5.0f, model);
  EXPECT_NEAR(rings[rings.size() / 2 + 1] - rings[rings.size() / 2], model.finest_m, 1e-5f);
  EXPECT_LT(rings.size(), 200u);
}

TEST(TunnelGradingTest, NoLengthOrNoStepGivesNoRings) {
  EXPECT_TRUE(GradedRings(0.0f, 0.0f, kMetre).empty());
  EXPECT_TRUE(GradedRings(std::nanf(""), 0.0f, kMetre).empty());
  EXPECT_TRUE(GradedRings(10.0f, 0.0f, {.finest_m = 0.0f, .growth = 0.1f}).empty());
  EXPECT_TRUE(GradedRings(10.0f, 0.0f, {.finest_m = 1.0f, .growth = -1.0f}).empty());
}

}  // namespace
}  // namespace ts::render
