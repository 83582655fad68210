// Distance markers and sensor marks against a real OpenGL context: a marker a few metres away in
// clear air shows, one far behind dense smoke does not (Beer–Lambert hides it), and a known
// sensor's box shows at the pixel its position projects to, the picked one in its own colour.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "synthetic_tunnel.h"
#include "ts/render/scene.h"

namespace ts::render {
namespace {

constexpr int kW = 640, kH = 360;
constexpr float kAspect = static_cast<float>(kW) / kH;

class MarkersRenderTest : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    if (HasFatalFailure()) return;
    // Clear air up to x = 20 m, dense smoke (optical density 0.5/m) beyond.
    const TemperatureGrid keyframe = testing::SyntheticKeyframe([](glm::vec3 p) { return p.x > 20 ? 90.0f : 20.0f; },
                                                                [](glm::vec3 p) { return p.x > 20 ? 0.5f : 0.0f; });
    auto scene = Scene::Create(renderer(), testing::SyntheticTunnel());
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    scene_ = std::move(*scene);
    ASSERT_TRUE(scene_->SetKeyframes(keyframe, keyframe).ok());
    auto target = renderer().CreateTarget(kW, kH);
    ASSERT_TRUE(target.ok()) << target.status().ToString();
    target_ = std::move(*target);
  }
  Image Draw(bool markers) {
    RenderOptions options;
    options.markers = markers;
    scene_->set_options(options);
    renderer().BindTarget(*target_);
    EXPECT_TRUE(scene_->Draw(camera_, kAspect, 0.0f, 600).ok());
    auto image = renderer().ReadPixels(*target_);
    return image.ok() ? *image : Image{};
  }
  // The pixel (column, row from the top) `p` projects to.
  glm::ivec2 Pixel(const glm::vec3& p) const {
    const glm::vec4 clip = camera_.Projection(kAspect) * camera_.View() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>((0.5f * ndc.x + 0.5f) * kW), static_cast<int>((0.5f - 0.5f * ndc.y) * kH)};
  }
  static glm::ivec3 At(const Image& image, glm::ivec2 px) {
    const std::uint8_t* c = &image.rgba[(static_cast<std::size_t>(px.y) * image.width + px.x) * 4];
    return {c[0], c[1], c[2]};
  }
  static int Difference(glm::ivec3 a, glm::ivec3 b) {
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
  }

  std::unique_ptr<Scene> scene_;
  std::unique_ptr<RenderTarget> target_;
  Camera camera_ = Camera::LookingAt({10, 0, 1.7f}, {60, 0, 1.7f});
};

// A marker's plate centre at metre `x` on the wall at y < 0; the upper middle of its top band.
glm::vec3 MarkerBand(float x) { return {x, -(5.0f - kMarkerWallGapM), kMarkerCentreZM + 0.15f}; }

TEST_F(MarkersRenderTest, NearMarkerInClearAirShows) {
  const Image without = Draw(false), with = Draw(true);
  const glm::ivec2 px = Pixel(MarkerBand(18));
  EXPECT_GT(Difference(At(with, px), At(without, px)), 60) << "at " << px.x << "," << px.y;
}

TEST_F(MarkersRenderTest, FarMarkerBehindDenseSmokeIsHidden) {
  // 20 m of smoke with K = 0.5 ln 10 per metre in front: exp(-23) of it comes through.
  const Image without = Draw(false), with = Draw(true);
  const glm::ivec2 px = Pixel(MarkerBand(40));
  EXPECT_LT(Difference(At(with, px), At(without, px)), 8) << "at " << px.x << "," << px.y;
}

TEST_F(MarkersRenderTest, SensorBoxShowsAtItsProjectedPixel) {
  const glm::vec3 sensor{16, 1.0f, 2.5f}, other{17, -2.0f, 1.0f};
  const Image without = Draw(false);
  const std::vector<glm::vec3> positions = {sensor, other};
  ASSERT_TRUE(scene_->SetSensors(positions, /*picked=*/1).ok());
  const Image with = Draw(false);
  const glm::ivec3 c = At(with, Pixel(sensor));
  EXPECT_GT(Difference(c, At(without, Pixel(sensor))), 60);
  EXPECT_GT(c.y, 200) << c.x << "," << c.y << "," << c.z;  // cyan
  EXPECT_GT(c.z, 200);
  EXPECT_LT(c.x, 150);
  const glm::ivec3 picked = At(with, Pixel(other));
  EXPECT_GT(picked.x, 200) << picked.x << "," << picked.y << "," << picked.z;  // magenta
  EXPECT_LT(picked.y, 150);
  ASSERT_TRUE(scene_->SetSensors({}, -1).ok());
}

TEST(MarkerCentresTest, OneEveryMetreOnEachWallAtEyeHeight) {
  const std::vector<glm::vec3> centres = MarkerCentres(testing::SyntheticTunnel());
  ASSERT_EQ(centres.size(), 2u * 99u);  // x = 1 .. 99 m in a 100 m tunnel
  testing::ExpectVecNear(centres[0], {1, -(5.0f - kMarkerWallGapM), kMarkerCentreZM});
  testing::ExpectVecNear(centres.back(), {99, 5.0f - kMarkerWallGapM, kMarkerCentreZM});
}

TEST(MarkerCentresTest, AModelTunnelsMarkersStandInsideItEveryFullScaleMetre) {
  // The FDS model tunnel: 10 x 0.4 x 0.3 m, LengthScale 0.06: a mark every 6 cm at 10.2 cm.
  TunnelScene model = testing::SyntheticTunnel();
  model.tunnel_size_m = {10.0f, 0.4f, 0.3f};
  const float s = LengthScale(model);
  ASSERT_NEAR(s, 0.06f, 1e-6f);
  const std::vector<glm::vec3> centres = MarkerCentres(model);
  ASSERT_EQ(centres.size(), 2u * 166u);  // ceil(10 / 0.06) - 1 marks on each wall
  testing::ExpectVecNear(centres[0], {s, -(0.2f - kMarkerWallGapM * s), kMarkerCentreZM * s});
  for (const glm::vec3& c : centres) {
    EXPECT_LT(c.x, 10.0f);
    EXPECT_LT(c.z + 0.5f * kMarkerHeightM * s, 0.3f);  // under the roof
    EXPECT_LT(std::abs(c.y) + 0.5f * kMarkerWidthM * s, 0.2f);  // off the walls
  }
}

}  // namespace
}  // namespace ts::render
