// The uncertainty hatching (hatching.h): its levels and stripes as pure functions, and the
// cross-section shader against HatchColour pixel by pixel on a real OpenGL context: untouched where
// the error estimate is small, struck through where it exceeds the threshold, grey beyond 3x.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gl_test_context.h"
#include "image_stats.h"
#include "synthetic_tunnel.h"
#include "ts/render/hatching.h"
#include "ts/render/scene.h"

namespace ts::render {
namespace {

constexpr float kCo = 700;         // ppm, on the default 0 .. 2000 scale
constexpr float kThreshold = 200;  // ppm: 10 % of that range

TEST(HatchingTest, LevelsFollowTheThreshold) {
  EXPECT_EQ(HatchLevelOf(0, kThreshold), HatchLevel::kNone);
  EXPECT_EQ(HatchLevelOf(kThreshold, kThreshold), HatchLevel::kNone);
  EXPECT_EQ(HatchLevelOf(kThreshold * 1.01f, kThreshold), HatchLevel::kLight);
  EXPECT_EQ(HatchLevelOf(kThreshold * 3, kThreshold), HatchLevel::kLight);
  EXPECT_EQ(HatchLevelOf(kThreshold * 3.01f, kThreshold), HatchLevel::kHeavy);
  EXPECT_EQ(HatchLevelOf(NAN, kThreshold), HatchLevel::kHeavy);
}

TEST(HatchingTest, StripesAreDiagonalAndSparse) {
  int on = 0;
  for (int y = 0; y < kStripePeriodPx; ++y) {
    for (int x = 0; x < kStripePeriodPx; ++x) {
      on += OnStripe(x, y) ? 1 : 0;
      EXPECT_EQ(OnStripe(x, y), OnStripe(x + 1, y - 1));  // constant along the diagonal
    }
  }
  EXPECT_EQ(on, kStripeWidthPx * kStripePeriodPx);  // 30 % of the pixels: the colour stays visible
}

TEST(HatchingTest, LightHatchingKeepsTheColourBetweenStripesHeavyGreysIt) {
  const glm::vec3 red(1, 0, 0);
  int off_x = 0;
  while (OnStripe(off_x, 0)) ++off_x;
  EXPECT_EQ(HatchColour(red, 2 * kThreshold, kThreshold, off_x, 0), red);
  EXPECT_EQ(HatchColour(red, 2 * kThreshold, kThreshold, 0, 0), red * kStripeShade);
  const glm::vec3 heavy = HatchColour(red, 5 * kThreshold, kThreshold, off_x, 0);
  EXPECT_LT(heavy.r - heavy.g, 0.25f);  // mostly grey, a hint of the colour
  EXPECT_GT(heavy.r, heavy.g);
}

class HatchingRenderTest : public testing::GlTest {
 protected:
  // The section x = 50 of CO at kCo with error estimate `error` everywhere, seen face on.
  Image DrawSection(float error, bool hatched) {
    TemperatureGrid keyframe = testing::SyntheticKeyframe([](glm::vec3) { return testing::kSyntheticAmbient; });
    keyframe.fields["co"] = std::vector<float>(keyframe.size(), kCo);
    keyframe.fields["co_error"] = std::vector<float>(keyframe.size(), error);
    auto scene = Scene::Create(renderer(), testing::SyntheticTunnel());
    EXPECT_TRUE(scene.ok()) << scene.status().ToString();
    if (!scene.ok()) return {};
    EXPECT_TRUE((*scene)->SetKeyframes(keyframe, keyframe).ok());
    CrossSectionSpec spec;
    spec.axis = SectionAxis::kX;
    spec.position_m = 50;
    spec.field = "co";
    EXPECT_TRUE(DefaultFieldScale("co", &spec.scale));
    if (hatched) spec.hatching = Hatching{"co_error", kThreshold};
    Status set = (*scene)->SetCrossSection(spec);
    EXPECT_TRUE(set.ok()) << set.ToString();
    auto target = renderer().CreateTarget(160, 90);
    EXPECT_TRUE(target.ok());
    if (!target.ok()) return {};
    renderer().BindTarget(**target);
    EXPECT_TRUE((*scene)->Draw(Camera::LookingAt({44, 0, 3}, {50, 0, 3}), 160.0f / 90.0f, 0.0f, 600).ok());
    auto image = renderer().ReadPixels(**target);
    return image.ok() ? *image : Image{};
  }

  // The largest channel difference between the picture and HatchColour over the middle 60 x 30
  // pixels (the plane fills them).
  static int WorstDifference(const Image& image, float error) {
    const glm::vec3 colour = MapColour(ColourScale::kGas, NormaliseToRange(kCo, 0, 2000));
    int worst = 0;
    for (int y = 30; y < 60; ++y) {
      for (int x = 50; x < 110; ++x) {
        const glm::vec3 want = 255.0f * HatchColour(colour, error, kThreshold, x, image.height - 1 - y);
        const std::uint8_t* px = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
        for (int c = 0; c < 3; ++c) worst = std::max(worst, static_cast<int>(std::abs(px[c] - want[c])));
      }
    }
    return worst;
  }
};

TEST_F(HatchingRenderTest, ShaderMatchesHatchColourAtEveryLevel) {
  for (float error : {0.0f, 2 * kThreshold, 5 * kThreshold}) {
    const Image image = DrawSection(error, true);
    ASSERT_EQ(image.width, 160);
    EXPECT_LE(WorstDifference(image, error), 2) << "error " << error;
  }
}

TEST_F(HatchingRenderTest, HeavyIsGreyerThanLightWhichIsDarkerThanNone) {
  const glm::dvec3 none = testing::MeanColour(DrawSection(0, true), 0.3, 0.3, 0.7, 0.7);
  const glm::dvec3 light = testing::MeanColour(DrawSection(2 * kThreshold, true), 0.3, 0.3, 0.7, 0.7);
  const glm::dvec3 heavy = testing::MeanColour(DrawSection(5 * kThreshold, true), 0.3, 0.3, 0.7, 0.7);
  const glm::dvec3 off = testing::MeanColour(DrawSection(5 * kThreshold, false), 0.3, 0.3, 0.7, 0.7);
  auto saturation = [](const glm::dvec3& c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}); };
  EXPECT_LT(glm::length(none - off), 2.0);  // no hatching without the option, nor below the threshold
  EXPECT_GT(glm::length(none - light), 30.0);
  EXPECT_GT(saturation(light), 120.0);  // the colour still reads under light hatching
  EXPECT_LT(saturation(heavy), 0.4 * saturation(none));
}

TEST_F(HatchingRenderTest, HatchingWithoutItsErrorFieldIsRefused) {
  TemperatureGrid keyframe = testing::SyntheticKeyframe([](glm::vec3) { return testing::kSyntheticAmbient; });
  keyframe.fields["co"] = std::vector<float>(keyframe.size(), kCo);
  auto scene = Scene::Create(renderer(), testing::SyntheticTunnel());
  ASSERT_TRUE(scene.ok());
  ASSERT_TRUE((*scene)->SetKeyframes(keyframe, keyframe).ok());
  CrossSectionSpec spec;
  spec.field = "co";
  spec.hatching = Hatching{"co_error", kThreshold};
  EXPECT_EQ((*scene)->SetCrossSection(spec).code(), StatusCode::kInvalidArgument);
  spec.hatching = Hatching{"co", 0};
  EXPECT_EQ((*scene)->SetCrossSection(spec).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ts::render
