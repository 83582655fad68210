// The viewer's pure pieces without a server or GL: tours (parsing, Catmull-Rom positions, linear
// times, frame counts), the walk recorder behind the dose, and the ray through a clicked pixel.
#include <cmath>

#include <gtest/gtest.h>

#include "camera_control.h"
#include "tour.h"
#include "walk.h"

namespace ts::viewer {
namespace {

constexpr const char* kTour = R"({"fps": 30, "keyframes": [
  {"at_s": 0, "t_s": 120, "position": [0, 0, 1.7], "look_at": [10, 0, 1.7]},
  {"at_s": 2, "t_s": 180, "position": [20, 2, 1.7], "look_at": [30, 0, 1.7]},
  {"at_s": 4, "t_s": 300, "position": [40, 0, 1.7], "look_at": [50, 0, 1.7]}]})";

TEST(TourTest, KeyframesAreHitAndTimesRunLinearly) {
  auto tour = ParseTour(kTour, "t.json");
  ASSERT_TRUE(tour.ok()) << tour.status().ToString();
  EXPECT_EQ(tour->frame_count(), 121);  // 4 s at 30 fps, both ends
  EXPECT_EQ(tour->At(2).position, glm::vec3(20, 2, 1.7f));
  EXPECT_DOUBLE_EQ(tour->At(1).t_s, 150);
  EXPECT_DOUBLE_EQ(tour->At(3).t_s, 240);
  EXPECT_DOUBLE_EQ(tour->Frame(120).t_s, 300);
  // Catmull-Rom: the path bends through the middle key, so halfway to it y is already above a
  // straight line's 1 (0.5 * (2 * 0 + (2 - 0) * 0.5 + ...) = 1.125).
  EXPECT_NEAR(tour->At(1).position.y, 1.125f, 1e-4f);
}

TEST(TourTest, ErrorsNameTheFileAndField) {
  auto bad = [](const char* text) { return ParseTour(text, "t.json").status().message(); };
  EXPECT_NE(bad(R"({"fps": 0, "keyframes": []})").find("t.json: fps"), std::string::npos);
  EXPECT_NE(bad(R"({"fps": 30})").find("t.json: keyframes: missing"), std::string::npos);
  EXPECT_NE(bad(R"({"fps": 30, "keyframes": [{"at_s": 0, "t_s": 0, "position": [0, 0, 1], "look_at": [1, 0, 1]},
                    {"at_s": 0, "t_s": 1, "position": [0, 0, 1], "look_at": [1, 0, 1]}]})")
                .find("t.json: keyframes[1].at_s"),
            std::string::npos);
  EXPECT_NE(bad(R"({"fps": 30, "keyframes": [{"at_s": 0, "t_s": 0, "position": [0, 0, 1], "look_at": [1, 0, 1],
                    "zoom": 2}]})")
                .find("keyframes[0].zoom: unknown field"),
            std::string::npos);
  EXPECT_NE(bad("{nope").find("t.json: not a JSON object"), std::string::npos);
  // Text that is not JSON: where it goes wrong; JSON that is not an object: no more to say.
  EXPECT_EQ(bad("{\"fps\": 30,\n nope").rfind("t.json: not a JSON object: 2:2: syntax error", 0), 0u)
      << bad("{\"fps\": 30,\n nope");
  EXPECT_EQ(bad("[1]"), "t.json: not a JSON object");
}

TEST(WalkTest, RecordsMovesAndTimeAndRestartsWhenTimeGoesBack) {
  WalkRecorder walk(glm::vec3(100, 8, 6));
  walk.Record({10, 0, 1.7f}, 100);
  walk.Record({10.1f, 0, 1.7f}, 101);  // neither 0.5 m nor 5 s: skipped
  walk.Record({11, 0, 1.7f}, 102);
  walk.Record({11, 0, 1.7f}, 102);  // time stood still (paused): skipped
  walk.Record({11, 20, 1.7f}, 110);  // outside the wall: held inside
  ASSERT_EQ(walk.waypoints().size(), 3u);
  EXPECT_LT(walk.waypoints()[2].position_m[1], 4.0);
  EXPECT_EQ(walk.Request("x").waypoints.size(), 3u);
  EXPECT_FALSE(walk.Request("x").speed_m_s.has_value());
  walk.Record({11, 0, 1.7f}, 50);  // rewound
  EXPECT_EQ(walk.waypoints().size(), 1u);
  EXPECT_EQ(*walk.waypoints()[0].time_s, 50);
}

TEST(ClickTest, CentrePixelLooksStraightAheadAndAPixelProjectsBack) {
  render::Camera camera = render::Camera::LookingAt({5, 0, 1.7f}, {50, 3, 4});
  const glm::vec3 centre = ClickDirection(camera, 800, 600, 400, 300);
  EXPECT_NEAR(glm::length(centre - camera.Forward()), 0.0f, 1e-4f);
  const glm::vec3 d = ClickDirection(camera, 800, 600, 100, 500);
  const glm::vec4 clip = camera.Projection(800.0f / 600.0f) * camera.View() * glm::vec4(camera.position() + 10.0f * d, 1);
  EXPECT_NEAR((clip.x / clip.w * 0.5 + 0.5) * 800, 100, 0.05);
  EXPECT_NEAR((0.5 - clip.y / clip.w * 0.5) * 600, 500, 0.05);
  auto request = ClickRequest("x", 12, camera, 800, 600, 100, 500);
  EXPECT_EQ(request.from_m[0], 5);
  EXPECT_NEAR(request.direction[1], d.y, 1e-6);
}

TEST(CameraControlTest, StrafeStepsSidewaysAndLookTilts) {
  render::Camera camera = render::Camera::LookingAt({0, 0, 1.7f}, {10, 0, 1.7f});
  Strafe(camera, 2);  // to the right of +x is -y
  EXPECT_NEAR(camera.position().y, -2.0f, 1e-5f);
  EXPECT_NEAR(camera.position().x, 0.0f, 1e-5f);
  Look(camera, 0, 0.3f, 1000);
  EXPECT_NEAR(camera.pitch(), 0.3f, 1e-5f);
  Look(camera, 0, 5.0f, 1000);
  EXPECT_LT(camera.pitch(), 1.51f);  // held off the vertical
}

}  // namespace
}  // namespace ts::viewer
