#include "convert.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

client::Keyframe SmallKeyframe() {
  client::Keyframe keyframe;
  keyframe.index = 7;
  keyframe.time_s = 12;
  keyframe.grid.origin_m = {0, -4.4, 0};
  keyframe.grid.spacing_m = {10, 4.4, 3.95};
  keyframe.grid.nx = 2, keyframe.grid.ny = 3, keyframe.grid.nz = 3;
  std::vector<float> values(18);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i);
  keyframe.fields.push_back({"temperature", "C", client::Encoding::kFloat32, values, 0});
  keyframe.fields.push_back({"optical_density", "1/m", client::Encoding::kQuant16, std::vector<float>(18, 0.5f), 1e-5});
  return keyframe;
}

TEST(ConvertTest, KeyframeBecomesGridWithTheSameLayout) {
  auto k = ToViewerKeyframe(SmallKeyframe());
  ASSERT_TRUE(k.ok()) << k.status().ToString();
  EXPECT_EQ(k->index, 7u);
  EXPECT_EQ(k->grid.nx, 2);
  EXPECT_EQ(k->grid.values_c[k->grid.Index(1, 2, 0)], 15.0f);  // (1*3 + 2)*3 + 0
  EXPECT_FLOAT_EQ(k->grid.Point(1, 2, 2).y, 4.4f);
  EXPECT_FLOAT_EQ(k->grid.Point(1, 2, 2).z, 7.9f);
  ASSERT_NE(k->grid.Field("optical_density"), nullptr);
  EXPECT_EQ((*k->grid.Field("optical_density"))[3], 0.5f);
}

TEST(ConvertTest, KeyframeWithoutTemperatureIsRejected) {
  client::Keyframe keyframe = SmallKeyframe();
  keyframe.fields.erase(keyframe.fields.begin());
  EXPECT_EQ(ToViewerKeyframe(keyframe).status().code(), StatusCode::kInvalidArgument);
}

TEST(ConvertTest, FieldOfTheWrongSizeIsRejectedByName) {
  client::Keyframe keyframe = SmallKeyframe();
  keyframe.fields[1].values.pop_back();
  auto k = ToViewerKeyframe(keyframe);
  EXPECT_EQ(k.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(k.status().message().find("optical_density"), std::string::npos) << k.status().message();
}

TEST(ConvertTest, SceneTakesGeometryThresholdsAndDisplayRange) {
  client::ExperimentMetadata m;
  m.tunnel_size_m = {853.4, 8.8, 7.9};
  m.fire_base_centre_m = {616.65, 0, 0};
  m.fire_size_m = {15.3, 3.6, 0.6};
  m.fire_temperature_c = 400;
  m.ranges["temperature_c"] = {0, 1100};
  render::TunnelScene scene = ToTunnelScene(m, 11.1f);
  EXPECT_FLOAT_EQ(scene.tunnel_size_m.x, 853.4f);
  EXPECT_FLOAT_EQ(scene.fire_base_centre_m.x, 616.65f);
  EXPECT_FLOAT_EQ(scene.ambient_c, 11.1f);
  EXPECT_FLOAT_EQ(scene.display_max_c, 1100.0f);
  EXPECT_FLOAT_EQ(scene.fire_temperature_c, 400.0f);
}

TEST(ConvertTest, SceneSpecAsksForTemperatureAndSmokeAlongTheTunnel) {
  client::ExperimentMetadata m;
  m.name = "memorial-615b";
  m.tunnel_size_m = {853.4, 8.8, 7.9};
  client::SceneSpec s = ViewerSceneSpec(m, client::Encoding::kQuant16);
  EXPECT_EQ(s.experiment, "memorial-615b");
  EXPECT_EQ(s.fields, (std::vector<std::string>{"temperature", "optical_density"}));
  EXPECT_EQ(s.nx, 108);  // about one slice every 8 m
  EXPECT_TRUE(s.nearest_sensor);  // the section's overlay of the distance to the nearest sensor
  EXPECT_EQ(s.encoding, client::Encoding::kQuant16);
  EXPECT_FALSE(s.box.has_value());
  EXPECT_FALSE(s.plane.has_value());
}

}  // namespace
}  // namespace ts::viewer
