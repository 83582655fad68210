// The volume layer's composite bound to the box of what was drawn: the same picture as the
// composite over every pixel, and ScreenBoundsOfBox's rectangle itself.
#include <array>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "ts/render/camera.h"
#include "ts/render/screen_bounds.h"
#include "ts/render/volume_layer.h"

namespace ts::render {
namespace {

constexpr int kW = 160, kH = 120;

glm::mat4 LookingDownX(float aspect) {
  const Camera camera = Camera::LookingAt({0, 0, 1}, {10, 0, 1});
  return camera.Projection(aspect) * camera.View();
}

TEST(ScreenBoundsTest, ABoxAheadCoversPartOfThePictureAndOneBehindAllOfIt) {
  const glm::mat4 vp = LookingDownX(float(kW) / kH);
  const PixelRect ahead = ScreenBoundsOfBox(vp, {20, -1, 0}, {22, 1, 2}, kW, kH, 0);
  EXPECT_GT(ahead.width, 0);
  EXPECT_LT(ahead.width, kW / 2);
  EXPECT_LT(ahead.height, kH / 2);
  EXPECT_NEAR(ahead.x + ahead.width / 2.0, kW / 2.0, 2.0);  // centred across, as the box is
  const PixelRect grown = ScreenBoundsOfBox(vp, {20, -1, 0}, {22, 1, 2}, kW, kH, 5);
  EXPECT_EQ(grown, (PixelRect{ahead.x - 5, ahead.y - 5, ahead.width + 10, ahead.height + 10}));
  EXPECT_EQ(ScreenBoundsOfBox(vp, {-5, -1, 0}, {22, 1, 2}, kW, kH, 0), (PixelRect{0, 0, kW, kH}));
}

TEST(ScreenBoundsTest, ABoxOffToTheSideCoversNothingAndAHugeOneIsClipped) {
  const glm::mat4 vp = LookingDownX(float(kW) / kH);
  const PixelRect aside = ScreenBoundsOfBox(vp, {20, 300, 0}, {22, 302, 2}, kW, kH, 3);
  EXPECT_EQ(aside.width * aside.height, 0);
  EXPECT_EQ(ScreenBoundsOfBox(vp, {1, -1e6f, -1e6f}, {30, 1e6f, 1e6f}, kW, kH, 3), (PixelRect{0, 0, kW, kH}));
}

class VolumeLayerTest : public testing::GlTest {
 protected:
  // A picture cleared grey, a translucent quad at x = 20 drawn into the layer, composited with
  // `drawn` (nullopt: over every pixel).
  Image Composite(const std::optional<VolumeLayer::DrawnBox>& drawn) {
    auto target = renderer().CreateTarget(kW, kH);
    auto layer = VolumeLayer::Create(renderer());
    auto program = renderer().CreateProgram(ShaderSpec{
        "layer_quad",
        {"quad.vert",
         "#version 330 core\nuniform mat4 u_view_projection;\nin vec3 a_position;\n"
         "void main() { gl_Position = u_view_projection * vec4(a_position, 1.0); }\n"},
        {"quad.frag", "#version 330 core\nout vec4 o_colour;\nvoid main() { o_colour = vec4(0.9, 0.3, 0.1, 0.6); }\n"},
        {"a_position"},
        {"u_view_projection"}});
    const std::array kLayout = {VertexAttribute{"a_position", 3}};
    auto quad = renderer().CreateMesh(kLayout, 4);
    EXPECT_TRUE(target.ok() && layer.ok() && program.ok() && quad.ok());
    if (!target.ok() || !layer.ok() || !program.ok() || !quad.ok()) return {};
    constexpr std::array<float, 12> kCorners = {20, -1, 0, 20, 1, 0, 20, 1, 2, 20, -1, 2};
    constexpr std::array<std::uint32_t, 6> kIndices = {0, 1, 2, 0, 2, 3};
    EXPECT_TRUE((*quad)->SetAttribute("a_position", kCorners).ok());
    EXPECT_TRUE((*quad)->SetTriangles(kIndices).ok());
    const glm::mat4 vp = LookingDownX(float(kW) / kH);
    (*program)->SetUniform("u_view_projection", vp);
    renderer().BindTarget(**target);
    renderer().Clear(glm::vec3(0.4f));
    EXPECT_TRUE((*layer)->Begin(renderer(), 2).ok());
    DrawState state;
    state.depth_write = false;
    state.blend = Blend::kLayer;
    EXPECT_TRUE(renderer().Draw(**program, **quad, state).ok());
    EXPECT_TRUE((*layer)->End(renderer(), vp, drawn).ok());
    auto image = renderer().ReadPixels(**target);
    return image.ok() ? *image : Image{};
  }
};

TEST_F(VolumeLayerTest, ACompositeBoundToTheDrawnBoxEqualsTheWholeOne) {
  const Image whole = Composite(std::nullopt);
  const Image bound = Composite(VolumeLayer::DrawnBox{{19.5f, -1.5f, -0.5f}, {20.5f, 1.5f, 2.5f}});
  ASSERT_EQ(whole.rgba.size(), std::size_t{kW * kH * 4});
  EXPECT_EQ(bound.rgba, whole.rgba);
  // The quad shows (the test would pass on a picture with nothing composited otherwise).
  const std::size_t centre = (std::size_t{kH / 2} * kW + kW / 2) * 4;
  EXPECT_GT(int(whole.rgba[centre]), int(whole.rgba[centre + 2]) + 40);
}

TEST_F(VolumeLayerTest, ABoxThatMissesWhatWasDrawnCutsItAndNothingDrawnCompositesNothing) {
  const Image whole = Composite(std::nullopt);
  const Image cut = Composite(VolumeLayer::DrawnBox{{19.5f, 0.5f, -0.5f}, {20.5f, 1.5f, 2.5f}});
  EXPECT_NE(cut.rgba, whole.rgba);
  const Image none = Composite(VolumeLayer::DrawnBox{.nothing = true});
  const std::size_t centre = (std::size_t{kH / 2} * kW + kW / 2) * 4;
  EXPECT_NEAR(int(none.rgba[centre]), int(none.rgba[centre + 2]), 1);  // the grey picture as it was
}

}  // namespace
}  // namespace ts::render
