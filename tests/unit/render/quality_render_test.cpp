// The fast path against --quality full on one picture: with the volume layer at full size the
// two agree to the 8-bit rounding of the layer (the skipped clear slices, the flame-less smoke
// program and the per-surface tunnel programs draw the same pixels), and at half size the mean
// difference stays small. Plus the slice classification the fast path relies on.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "image_stats.h"
#include "synthetic_tunnel.h"
#include "ts/render/scene.h"

namespace ts::render {
namespace {

constexpr int kW = 320, kH = 180;

// Flames over the fire box at x = 60 m, smoke thickening downstream, clear air upstream.
TemperatureGrid FireKeyframe() {
  return testing::SyntheticKeyframe(
      [](glm::vec3 p) {
        if (std::abs(p.x - 60) <= 4 && std::abs(p.y) <= 3 && p.z <= 3) return 900.0f;
        return p.x > 56 ? 150.0f : 20.0f;
      },
      [](glm::vec3 p) { return p.x > 56 ? 0.02f * (p.x - 56) / 4 : 0.0f; });
}

class QualityRenderTest : public testing::GlTest {
 protected:
  Image Draw(const RenderOptions& options) {
    auto scene = Scene::Create(renderer(), testing::SyntheticTunnel());
    EXPECT_TRUE(scene.ok()) << scene.status().ToString();
    if (!scene.ok()) return {};
    const TemperatureGrid keyframe = FireKeyframe();
    EXPECT_TRUE((*scene)->SetKeyframes(keyframe, keyframe).ok());
    (*scene)->set_particles_enabled(false);  // random billboards would differ between scenes
    (*scene)->set_options(options);
    auto target = renderer().CreateTarget(kW, kH);
    EXPECT_TRUE(target.ok());
    if (!target.ok()) return {};
    renderer().BindTarget(**target);
    EXPECT_TRUE((*scene)->Draw(Camera::LookingAt({40, 1, 1.7f}, {100, 0, 1.7f}), float(kW) / kH, 0.0f, 700).ok());
    auto image = renderer().ReadPixels(**target);
    return image.ok() ? *image : Image{};
  }
  static double MeanDifference(const Image& a, const Image& b, int* max) {
    double sum = 0;
    *max = 0;
    for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) {
      if (i % 4 == 3) continue;
      const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
      sum += d;
      *max = std::max(*max, d);
    }
    return sum / (3.0 * kW * kH);
  }
  // The share of pixels whose largest channel difference exceeds `levels`.
  static double ShareOver(const Image& a, const Image& b, int levels) {
    long over = 0;
    for (std::size_t p = 0; p + 3 < a.rgba.size() && p + 3 < b.rgba.size(); p += 4) {
      int worst = 0;
      for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
      over += worst > levels;
    }
    return static_cast<double>(over) / (kW * kH);
  }
};

TEST_F(QualityRenderTest, FastAtFullSizeMatchesFullQuality) {
  const Image full = Draw({.quality = Quality::kFull, .volume_scale = 2});
  const Image fast = Draw({.quality = Quality::kFast, .volume_scale = 1, .vertex_light = false});
  int max = 0;
  EXPECT_LT(MeanDifference(full, fast, &max), 0.5);
  EXPECT_LE(max, 4);
}

// The light interpolated between the graded mesh's vertices against the light per pixel: the
// same picture but for a few levels, with the fire's light and the lamps in view.
TEST_F(QualityRenderTest, VertexLightStaysCloseToPixelLight) {
  const Image pixel = Draw({.quality = Quality::kFast, .volume_scale = 1, .vertex_light = false});
  const Image vertex = Draw({.quality = Quality::kFast, .volume_scale = 1, .vertex_light = true});
  int max = 0;
  const double mean = MeanDifference(pixel, vertex, &max);
  EXPECT_GT(mean, 0.0);  // the interpolation is drawn, not the pixel path again
  EXPECT_LT(mean, 0.5) << "max " << max;
  EXPECT_LT(ShareOver(pixel, vertex, 16), 0.002);
}

TEST_F(QualityRenderTest, FastAtHalfSizeStaysCloseToFullQuality) {
  const Image full = Draw({.quality = Quality::kFull, .volume_scale = 2});
  const Image fast = Draw({.quality = Quality::kFast, .volume_scale = 2});
  int max = 0;
  EXPECT_LT(MeanDifference(full, fast, &max), 2.0) << "max " << max;
}

// The effects panel's switches: each changes the picture the way its effect says.
TEST_F(QualityRenderTest, EachEffectCanBeSwitchedOff) {
  const auto brightness = [](const Image& i) {
    const glm::dvec3 c = testing::MeanColour(i);
    return c.r + c.g + c.b;
  };
  const Image all = Draw({});
  const Image no_smoke = Draw({.smoke = false});
  const Image bright_lamps = Draw({.lamps_follow_smoke = false});
  const Image no_fire_light = Draw({.fire_light = false});
  int max = 0;
  EXPECT_GT(MeanDifference(all, no_smoke, &max), 1.0);  // the smoke downstream is gone
  EXPECT_GT(brightness(bright_lamps), brightness(all) + 1.0);  // lamps under the smoke at full strength
  EXPECT_LT(brightness(no_fire_light), brightness(all) - 0.1);  // the fire's glow is gone
}

TEST_F(QualityRenderTest, SlicesAreClassifiedByTheirKeyframes) {
  auto smoke = SmokeSlices::Create(renderer(), testing::SyntheticTunnel());
  ASSERT_TRUE(smoke.ok());
  const TemperatureGrid keyframe = FireKeyframe();
  ASSERT_TRUE((*smoke)->SetKeyframes(renderer(), keyframe, keyframe).ok());
  EXPECT_EQ((*smoke)->kind(0), SmokeSlices::SliceKind::kClear);            // x = 0: clear air
  EXPECT_EQ((*smoke)->kind(15), SmokeSlices::SliceKind::kSmokeAndFlame);   // x = 60: burning
  EXPECT_EQ((*smoke)->kind(20), SmokeSlices::SliceKind::kSmokeOnly);       // x = 80: smoke
}

}  // namespace
}  // namespace ts::render
