#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "image_stats.h"
#include "synthetic_tunnel.h"
#include "ts/render/scene.h"

namespace ts::render {
namespace {

using testing::DistinctColours;
using testing::MeanColour;
using testing::MeanDifference;

constexpr float kAmbient = testing::kSyntheticAmbient;
using testing::SyntheticTunnel;

// A keyframe over the whole synthetic tunnel: 26 slices 4 m apart, 6 x 5 points each.
TemperatureGrid Keyframe(const std::function<float(glm::vec3)>& temperature, double time_s = 0) {
  return testing::SyntheticKeyframe(temperature, nullptr, time_s);
}

TemperatureGrid Uniform(float t_c) {
  return Keyframe([t_c](glm::vec3) { return t_c; });
}

class SceneRenderTest : public testing::GlTest {
 protected:
  // Renders the synthetic tunnel from 10 m inside the portal looking down the tunnel.
  Image Render(const std::optional<std::pair<TemperatureGrid, TemperatureGrid>>& keyframes, float mix = 0,
               Camera camera = Camera::LookingAt({10, 0, 1.7f}, {100, 0, 2.5f})) {
    auto scene = Scene::Create(renderer(), SyntheticTunnel());
    EXPECT_TRUE(scene.ok()) << scene.status().ToString();
    if (!scene.ok()) return {};
    if (keyframes) {
      Status s = (*scene)->SetKeyframes(keyframes->first, keyframes->second);
      EXPECT_TRUE(s.ok()) << s.ToString();
    }
    auto target = renderer().CreateTarget(160, 90);
    EXPECT_TRUE(target.ok()) << target.status().ToString();
    if (!target.ok()) return {};
    renderer().BindTarget(**target);
    Status drawn = (*scene)->Draw(camera, 160.0f / 90.0f, mix, 600.0f);
    EXPECT_TRUE(drawn.ok()) << drawn.ToString();
    auto image = renderer().ReadPixels(**target);
    EXPECT_TRUE(image.ok()) << image.status().ToString();
    return image.ok() ? *image : Image{};
  }
};

TEST_F(SceneRenderTest, SyntheticFrameGivesNonUniformPixels) {
  // Hot near the fire and under the ceiling downstream of it, ambient upstream.
  TemperatureGrid frame = Keyframe([](glm::vec3 p) {
    return p.x < 50 ? kAmbient : kAmbient + 500.0f * std::exp(-(p.x - 60) * (p.x - 60) / 400.0f) + 20.0f * p.z;
  });
  Image image = Render(std::make_pair(frame, frame));
  ASSERT_EQ(image.rgba.size(), 160u * 90u * 4u);
  EXPECT_GT(DistinctColours(image), 100u);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255) << "pixel " << i / 4;
}

TEST_F(SceneRenderTest, AmbientSlicesDrawNothing) {
  Image without = Render(std::nullopt);
  Image cold = Render(std::make_pair(Uniform(kAmbient), Uniform(kAmbient)));
  EXPECT_EQ(MeanDifference(without, cold), 0.0);
}

TEST_F(SceneRenderTest, HotSlicesLookDifferentFromColdOnes) {
  Image cold = Render(std::make_pair(Uniform(kAmbient), Uniform(kAmbient)));
  Image smoky = Render(std::make_pair(Uniform(250), Uniform(250)));
  EXPECT_GT(MeanDifference(cold, smoky), 15.0);
  // Smoke is grey: it pulls the picture towards neutral, it does not tint it.
  glm::dvec3 centre = MeanColour(smoky, 0.3, 0.3, 0.7, 0.7);
  EXPECT_NEAR(centre.r, centre.b, 25.0);
}

TEST_F(SceneRenderTest, SlicesAboveFireTemperatureLookLikeFlame) {
  Image flame = Render(std::make_pair(Uniform(900), Uniform(900)));
  glm::dvec3 centre = MeanColour(flame, 0.3, 0.3, 0.7, 0.7);
  EXPECT_GT(centre.r, centre.b + 80.0) << "r " << centre.r << " g " << centre.g << " b " << centre.b;
}

TEST_F(SceneRenderTest, MixInterpolatesBetweenKeyframes) {
  const auto pair = std::make_pair(Uniform(kAmbient), Uniform(250));
  Image cold = Render(std::make_pair(Uniform(kAmbient), Uniform(kAmbient)));
  Image smoky = Render(std::make_pair(Uniform(250), Uniform(250)));
  EXPECT_EQ(MeanDifference(Render(pair, 0.0f), cold), 0.0);
  EXPECT_LT(MeanDifference(Render(pair, 1.0f), smoky), 1.0);
  Image half = Render(pair, 0.5f);
  EXPECT_GT(MeanDifference(half, cold), 3.0);
  EXPECT_GT(MeanDifference(half, smoky), 3.0);
}

TEST_F(SceneRenderTest, UnknownValuesDrawNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Image without = Render(std::nullopt);
  Image unknown = Render(std::make_pair(Uniform(nan), Uniform(nan)));
  EXPECT_EQ(MeanDifference(without, unknown), 0.0);
}

TEST_F(SceneRenderTest, SmokeOnlyWhereItIsHot) {
  // Hot only from x = 80 on, clear of the fire box (whose glow would light the whole tunnel):
  // looking back upstream from x = 30 sees no smoke. The one lamp over the smoke (87.5 m) dims
  // (seed section 5.3.7), which the far end of the view shows as a hair less light.
  TemperatureGrid frame = Keyframe([](glm::vec3 p) { return p.x >= 80 ? 300.0f : kAmbient; });
  const Camera upstream = Camera::LookingAt({30, 0, 1.7f}, {0, 0, 1.7f});
  const Camera downstream = Camera::LookingAt({30, 0, 1.7f}, {100, 0, 1.7f});
  EXPECT_LT(MeanDifference(Render(std::make_pair(frame, frame), 0, upstream), Render(std::nullopt, 0, upstream)), 0.5);
  // The hot stretch fills only the middle of the downstream view, 50 m ahead.
  const glm::dvec3 smoky = MeanColour(Render(std::make_pair(frame, frame), 0, downstream), 0.45, 0.45, 0.55, 0.55);
  const glm::dvec3 clear = MeanColour(Render(std::nullopt, 0, downstream), 0.45, 0.45, 0.55, 0.55);
  EXPECT_GT(glm::length(smoky - clear), 20.0);
}

TEST_F(SceneRenderTest, KeyframesOnDifferentGridsAreRejected) {
  auto scene = Scene::Create(renderer(), SyntheticTunnel());
  ASSERT_TRUE(scene.ok());
  TemperatureGrid a = Uniform(100);
  TemperatureGrid b = Uniform(100);
  b.spacing_m.x = 3;
  EXPECT_EQ((*scene)->SetKeyframes(a, b).code(), StatusCode::kInvalidArgument);
  b = Uniform(100);
  b.values_c.pop_back();
  EXPECT_EQ((*scene)->SetKeyframes(a, b).code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE((*scene)->has_keyframes());
}

TEST(DefaultCameraTest, LooksFromThePortalTowardsTheFire) {
  Camera camera = DefaultCamera(SyntheticTunnel());
  EXPECT_FLOAT_EQ(camera.position().x, 5.0f);
  EXPECT_NEAR(camera.position().z, 1.7f, 1e-5f);
  EXPECT_NEAR(camera.Forward().x, 1.0f, 1e-5f);
}

}  // namespace
}  // namespace ts::render
