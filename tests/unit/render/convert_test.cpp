#include "convert.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

client::Frame SmallFrame() {
  client::Frame frame;
  frame.time_s = 12;
  frame.origin_m = {0, -4.4, 0};
  frame.spacing_m = {10, 4.4, 3.95};
  frame.nx = 2, frame.ny = 3, frame.nz = 3;
  std::vector<float> values(18);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i);
  frame.fields["temperature"] = values;
  return frame;
}

TEST(ConvertTest, FrameBecomesGridWithTheSameLayout) {
  auto grid = ToTemperatureGrid(SmallFrame());
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  EXPECT_EQ(grid->nx, 2);
  EXPECT_EQ(grid->values_c[grid->Index(1, 2, 0)], 15.0f);  // (1*3 + 2)*3 + 0
  EXPECT_FLOAT_EQ(grid->Point(1, 2, 2).y, 4.4f);
  EXPECT_FLOAT_EQ(grid->Point(1, 2, 2).z, 7.9f);
}

TEST(ConvertTest, FrameWithoutTemperatureIsRejected) {
  client::Frame frame = SmallFrame();
  frame.fields = {{"co", std::vector<float>(18)}};
  EXPECT_EQ(ToTemperatureGrid(frame).status().code(), StatusCode::kInvalidArgument);
}

TEST(ConvertTest, FieldOfTheWrongSizeIsRejected) {
  client::Frame frame = SmallFrame();
  frame.fields["temperature"].pop_back();
  EXPECT_EQ(ToTemperatureGrid(frame).status().code(), StatusCode::kInvalidArgument);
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

TEST(ConvertTest, KeyframeRequestAsksForTemperatureAlongTheTunnel) {
  client::ExperimentMetadata m;
  m.name = "memorial-615b";
  m.tunnel_size_m = {853.4, 8.8, 7.9};
  client::FrameRequest r = KeyframeRequest(m, 1188.5);
  EXPECT_EQ(r.experiment, "memorial-615b");
  EXPECT_EQ(r.time_s, 1188.5);
  EXPECT_EQ(r.fields, std::vector<std::string>{"temperature"});
  EXPECT_EQ(r.nx, 108);  // about one slice every 8 m
  EXPECT_FALSE(r.region_lo_m.has_value());
}

}  // namespace
}  // namespace ts::viewer
