// The rendering effects against a real OpenGL context: Beer–Lambert smoke from optical density,
// flames at the fire box, a cross-section's pixels against the pure colour map, lamps under smoke.
#include <cmath>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "image_stats.h"
#include "synthetic_tunnel.h"
#include "ts/render/scene.h"

namespace ts::render {
namespace {

using testing::MeanColour;

constexpr float kAmbient = testing::kSyntheticAmbient;

TunnelScene Tunnel() { return testing::SyntheticTunnel(); }

TemperatureGrid Keyframe(const std::function<float(glm::vec3)>& temperature,
                         const std::function<float(glm::vec3)>& od = nullptr) {
  return testing::SyntheticKeyframe(temperature, od);
}

class EffectsRenderTest : public testing::GlTest {
 protected:
  Image Draw(Scene& scene, const Camera& camera, float time_s = 600) {
    auto target = renderer().CreateTarget(160, 90);
    EXPECT_TRUE(target.ok()) << target.status().ToString();
    if (!target.ok()) return {};
    renderer().BindTarget(**target);
    Status drawn = scene.Draw(camera, 160.0f / 90.0f, 0.0f, time_s);
    EXPECT_TRUE(drawn.ok()) << drawn.ToString();
    auto image = renderer().ReadPixels(**target);
    return image.ok() ? *image : Image{};
  }
  std::unique_ptr<Scene> MakeScene(const TemperatureGrid& keyframe) {
    auto scene = Scene::Create(renderer(), Tunnel());
    EXPECT_TRUE(scene.ok()) << scene.status().ToString();
    if (!scene.ok()) return nullptr;
    Status bound = (*scene)->SetKeyframes(keyframe, keyframe);
    EXPECT_TRUE(bound.ok()) << bound.ToString();
    return std::move(*scene);
  }
};

double Brightness(const glm::dvec3& c) { return (c.r + c.g + c.b) / 3.0; }

// Ambient air with CO at 700 ppm everywhere.
TemperatureGrid CoKeyframe() {
  TemperatureGrid keyframe = Keyframe([](glm::vec3) { return kAmbient; });
  keyframe.fields["co"] = std::vector<float>(keyframe.size(), 700.0f);
  return keyframe;
}

// A section across the tunnel at x = 50 m, coloured by CO on its default scale.
CrossSectionSpec CoSectionAt50() {
  CrossSectionSpec spec;
  spec.axis = SectionAxis::kX;
  spec.position_m = 50;
  spec.field = "co";
  EXPECT_TRUE(DefaultFieldScale("co", &spec.scale));
  return spec;
}

TEST_F(EffectsRenderTest, SmokeIsDarkerDownstreamThanUpstreamLate) {
  // Late in a fire with the flow to +x: warm, dense smoke downstream of the fire, clear air upstream.
  auto scene = MakeScene(Keyframe([](glm::vec3 p) { return p.x > 60 ? 150.0f : kAmbient; },
                                  [](glm::vec3 p) { return p.x > 60 ? 0.4f : 0.0f; }));
  ASSERT_NE(scene, nullptr);
  const glm::dvec3 down = MeanColour(Draw(*scene, Camera::LookingAt({56, 0, 1.7f}, {100, 0, 1.7f}), 1500), 0.3, 0.3, 0.7, 0.7);
  const glm::dvec3 up = MeanColour(Draw(*scene, Camera::LookingAt({56, 0, 1.7f}, {0, 0, 1.7f}), 1500), 0.3, 0.3, 0.7, 0.7);
  EXPECT_LT(Brightness(down) + 30.0, Brightness(up)) << "down " << Brightness(down) << " up " << Brightness(up);
}

TEST_F(EffectsRenderTest, DenserSmokeHidesMore) {
  // Beer–Lambert: the same view through optical density 0.05/m and 0.5/m; the portal (bright
  // daylight) shows through the thin smoke, not through the thick.
  const Camera view = Camera::LookingAt({30, 0, 1.7f}, {100, 0, 1.7f});
  auto thin = MakeScene(Keyframe([](glm::vec3) { return 60.0f; }, [](glm::vec3) { return 0.05f; }));
  auto thick = MakeScene(Keyframe([](glm::vec3) { return 60.0f; }, [](glm::vec3) { return 0.5f; }));
  ASSERT_NE(thin, nullptr);
  ASSERT_NE(thick, nullptr);
  const double b_thin = Brightness(MeanColour(Draw(*thin, view), 0.45, 0.45, 0.55, 0.55));
  const double b_thick = Brightness(MeanColour(Draw(*thick, view), 0.45, 0.45, 0.55, 0.55));
  EXPECT_GT(b_thin, b_thick + 20.0) << "thin " << b_thin << " thick " << b_thick;
}

TEST_F(EffectsRenderTest, FlamesAreFireColouredAtTheFireBox) {
  // Burning over the box and just above it, ambient elsewhere.
  auto scene = MakeScene(Keyframe([](glm::vec3 p) {
    return std::abs(p.x - 60) <= 4 && std::abs(p.y) <= 3 && p.z <= 3 ? 900.0f : kAmbient;
  }));
  ASSERT_NE(scene, nullptr);
  const Image image = Draw(*scene, Camera::LookingAt({45, 0, 1.7f}, {60, 0, 1.2f}));
  EXPECT_FALSE(scene->particles().particles().empty());
  const glm::dvec3 c = MeanColour(image, 0.4, 0.4, 0.6, 0.6);
  EXPECT_GT(c.r, c.b + 80.0) << "r " << c.r << " g " << c.g << " b " << c.b;
  EXPECT_GT(c.r, 150.0);
}

TEST_F(EffectsRenderTest, CrossSectionPixelMatchesTheColourMap) {
  auto scene = MakeScene(CoKeyframe());
  ASSERT_NE(scene, nullptr);
  const CrossSectionSpec spec = CoSectionAt50();
  Status set = scene->SetCrossSection(spec);
  ASSERT_TRUE(set.ok()) << set.ToString();
  ASSERT_NE(scene->colour_bar(), nullptr);
  EXPECT_EQ(scene->colour_bar()->title, "co (ppm)");
  const Image image = Draw(*scene, Camera::LookingAt({44, 0, 3}, {50, 0, 3}));
  const glm::vec3 want = 255.0f * MapColour(ColourScale::kGas, NormaliseToRange(700, spec.scale.lo, spec.scale.hi));
  const std::uint8_t* px = &image.rgba[(45u * 160u + 80u) * 4u];
  EXPECT_NEAR(px[0], want.r, 2.0);
  EXPECT_NEAR(px[1], want.g, 2.0);
  EXPECT_NEAR(px[2], want.b, 2.0);
}

TEST_F(EffectsRenderTest, CrossSectionDrawsLinesOfDistanceToTheNearestSensor) {
  // The distance to the nearest sensor grows 4 m per metre away from z = 3 m; the grid's largest
  // spacing is 4 m, so lines lie at z = 3 +- 1, 2, 3 m, and none halfway between.
  TemperatureGrid keyframe = CoKeyframe();
  auto scene = MakeScene(keyframe);
  ASSERT_NE(scene, nullptr);
  ASSERT_TRUE(scene->SetCrossSection(CoSectionAt50()).ok());
  const Camera camera = Camera::LookingAt({44, 0, 3}, {50, 0, 3});
  const Image plain = Draw(*scene, camera);
  std::vector<float>& nearest = keyframe.fields["nearest_sensor_m"];
  nearest.resize(keyframe.size());
  for (int i = 0; i < keyframe.nx; ++i)
    for (int j = 0; j < keyframe.ny; ++j)
      for (int k = 0; k < keyframe.nz; ++k) nearest[keyframe.Index(i, j, k)] = 4.0f * std::abs(keyframe.Point(i, j, k).z - 3.0f);
  ASSERT_TRUE(scene->SetKeyframes(keyframe, keyframe).ok());
  const Image lined = Draw(*scene, camera);
  auto row_of = [&](float z) {
    const glm::vec4 clip = camera.Projection(160.0f / 90.0f) * camera.View() * glm::vec4(50, 0, z, 1);
    return static_cast<int>((0.5f - 0.5f * clip.y / clip.w) * 90.0f);
  };
  auto brightness = [](const Image& im, int row) {
    const std::uint8_t* px = &im.rgba[(static_cast<std::size_t>(row) * 160u + 80u) * 4u];
    return px[0] + px[1] + px[2];
  };
  const int on_line = row_of(4.0f), between = row_of(4.5f);
  EXPECT_LT(brightness(lined, on_line), 0.6 * brightness(plain, on_line)) << "row " << on_line;
  EXPECT_NEAR(brightness(lined, between), brightness(plain, between), 6) << "row " << between;
}

TEST_F(EffectsRenderTest, CrossSectionOfAMissingFieldIsRefused) {
  auto scene = MakeScene(Keyframe([](glm::vec3) { return kAmbient; }));
  ASSERT_NE(scene, nullptr);
  CrossSectionSpec spec;
  spec.field = "o2";
  EXPECT_EQ(scene->SetCrossSection(spec).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(scene->colour_bar(), nullptr);
}

TEST_F(EffectsRenderTest, LampsAreDimmerUnderDenseSmoke) {
  // Dense smoke over x >= 50 only: the lamps there dim, those upstream do not.
  auto scene = MakeScene(Keyframe([](glm::vec3 p) { return p.x >= 50 ? 120.0f : kAmbient; },
                                  [](glm::vec3 p) { return p.x >= 50 ? 0.6f : 0.0f; }));
  ASSERT_NE(scene, nullptr);
  Draw(*scene, Camera::LookingAt({10, 0, 1.7f}, {100, 0, 1.7f}));
  const std::vector<float>& lamps = scene->lamp_intensity();
  ASSERT_EQ(lamps.size(), 4u);  // at 12.5, 37.5, 62.5, 87.5 m
  EXPECT_FLOAT_EQ(lamps[0], 1.0f);
  EXPECT_LT(lamps[3], 0.1f);

  // On the picture: the road under the last lamp, seen from below the ceiling, with the sampled
  // intensities against all lamps at full strength (the tunnel alone, so the smoke's own
  // darkening does not count).
  auto tunnel = TunnelMesh::Create(renderer(), Tunnel());
  ASSERT_TRUE(tunnel.ok()) << tunnel.status().ToString();
  auto target = renderer().CreateTarget(160, 90);
  ASSERT_TRUE(target.ok());
  const Camera camera = Camera::LookingAt({80, 0, 5}, {87.5f, 0, 0});
  auto road = [&](const std::vector<float>& intensity) {
    FrameContext frame;
    frame.view_projection = camera.Projection(160.0f / 90.0f) * camera.View();
    frame.camera_position = camera.position();
    frame.camera_forward = camera.Forward();
    frame.lamp_intensity = intensity;
    renderer().BindTarget(**target);
    renderer().Clear(TunnelMesh::BackgroundColour());
    EXPECT_TRUE((*tunnel)->Draw(renderer(), frame).ok());
    auto image = renderer().ReadPixels(**target);
    return image.ok() ? Brightness(MeanColour(*image, 0.4, 0.4, 0.6, 0.6)) : 0.0;
  };
  const double clear = road({1, 1, 1, 1});
  const double smoky = road(lamps);
  EXPECT_LT(smoky + 20.0, clear) << "smoky " << smoky << " clear " << clear;
}

}  // namespace
}  // namespace ts::render
