#include "ts/render/smoke_slices.h"

#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "ts/render/tunnel_scene.h"

namespace ts::render {
namespace {

TEST(SmokeSlicesTest, BackToFrontDrawsFarthestSliceFirst) {
  const std::vector<float> x = {0, 10, 20, 30, 40};
  EXPECT_EQ(BackToFront(x, 12), (std::vector<int>{4, 3, 0, 2, 1}));
  EXPECT_EQ(BackToFront(x, -5), (std::vector<int>{4, 3, 2, 1, 0}));
}

TEST(SmokeSlicesTest, SliceTrianglesCoverEveryCellTwice) {
  const std::vector<std::uint32_t> t = SliceTriangles(3, 4);
  EXPECT_EQ(t.size(), 2u * 3u * 6u);  // (ny-1)*(nz-1) cells, two triangles each
  std::set<std::uint32_t> used(t.begin(), t.end());
  EXPECT_EQ(used.size(), 12u);  // every vertex is used
  EXPECT_EQ(*used.rbegin(), 11u);
}

TEST(SmokeSlicesTest, TooSmallSliceHasNoTriangles) {
  EXPECT_TRUE(SliceTriangles(1, 5).empty());
}

TEST(SmokeSlicesTest, OverTheFuelTheGasBurnsFromFortyPerCentOfTheThresholdsRise) {
  TunnelScene scene;  // fire box 2 x 2 m at x = 50, ambient 20 degC
  EXPECT_FLOAT_EQ(BurningTemperatureC(scene, {50, 0, 3}, 180), 20 + 2.5f * 160);
  EXPECT_FLOAT_EQ(BurningTemperatureC(scene, {50.9f, 0.9f, 1}, 180), 20 + 2.5f * 160);  // inside, near a corner
}

TEST(SmokeSlicesTest, AwayFromTheFuelOrAtAmbientTheTemperatureIsItsOwn) {
  TunnelScene scene;
  EXPECT_FLOAT_EQ(BurningTemperatureC(scene, {52, 0, 3}, 180), 180);  // 1 m out, beyond the 0.5 m fade
  EXPECT_FLOAT_EQ(BurningTemperatureC(scene, {50, 0, 3}, 15), 15);    // below ambient: unchanged
  const float fading = BurningTemperatureC(scene, {51.25f, 0, 3}, 180);  // halfway through the fade
  EXPECT_GT(fading, 180);
  EXPECT_LT(fading, 20 + 2.5f * 160);
}

TEST(TunnelSceneTest, LampsAreEvenlySpacedUnderTheCeiling) {
  TunnelScene scene;
  scene.tunnel_size_m = {853.4f, 8.8f, 7.9f};
  const std::vector<glm::vec3> lamps = LampPositions(scene);
  ASSERT_EQ(lamps.size(), 28u);  // about one every 30 m
  const float spacing = lamps[1].x - lamps[0].x;
  for (std::size_t i = 1; i < lamps.size(); ++i) EXPECT_NEAR(lamps[i].x - lamps[i - 1].x, spacing, 1e-3f);
  EXPECT_NEAR(lamps.front().x, 0.5f * spacing, 1e-3f);
  EXPECT_NEAR(lamps.back().x, 853.4f - 0.5f * spacing, 1e-2f);
  for (const auto& lamp : lamps) EXPECT_LT(lamp.z, 7.9f);
}

TEST(TunnelSceneTest, ShortTunnelStillGetsFourLamps) {
  TunnelScene scene;
  scene.tunnel_size_m = {20, 3, 2};
  EXPECT_EQ(LampPositions(scene).size(), 4u);
}

}  // namespace
}  // namespace ts::render
