// The wall's frustum maths, the session camera, the wall and session flags, and the files the
// window writes (a flown tour read back by tour.h's parser, saved viewpoints). No server, no GL.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "options.h"
#include "session_camera.h"
#include "tour.h"
#include "tour_writer.h"
#include "viewpoints.h"
#include "ts/testing/temp_dir.h"
#include "wall_frustum.h"

namespace ts::viewer {
namespace {

constexpr float kFov = 1.0f, kNear = 0.1f, kFar = 500.0f;

// Where a point in front of the camera lands in a projection's normalised device coordinates.
glm::vec2 Ndc(const glm::mat4& projection, const glm::vec3& eye_space) {
  const glm::vec4 clip = projection * glm::vec4(eye_space, 1.0f);
  return glm::vec2(clip) / clip.w;
}

TEST(WallFrustumTest, OneTileIsTheWholeSymmetricFrustum) {
  const WallLayout wall{1, 1, 640, 360, 0};
  const Frustum full = SymmetricFrustum(kFov, 640.0f / 360.0f, kNear, kFar);
  const glm::mat4 tile = ProjectionMatrix(TileFrustum(full, wall, 0, 0));
  const glm::mat4 perspective = glm::perspective(kFov, 640.0f / 360.0f, kNear, kFar);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(tile[c][r], perspective[c][r], 1e-5f) << c << "," << r;
  }
}

TEST(WallFrustumTest, TwoTilesSplitTheFrustumAtItsCentreWithoutABezel) {
  const WallLayout wall{2, 1, 320, 360, 0};
  const Frustum full = SymmetricFrustum(kFov, 640.0f / 360.0f, kNear, kFar);
  const Frustum left = TileFrustum(full, wall, 0, 0), right = TileFrustum(full, wall, 1, 0);
  EXPECT_FLOAT_EQ(left.left, full.left);
  EXPECT_NEAR(left.right, 0.0f, 1e-7f);
  EXPECT_NEAR(right.left, 0.0f, 1e-7f);
  EXPECT_FLOAT_EQ(right.right, full.right);
  EXPECT_FLOAT_EQ(left.top, full.top);
  EXPECT_FLOAT_EQ(right.bottom, full.bottom);
  // A point on the view axis lies on the join: the right edge of one, the left edge of the other.
  EXPECT_NEAR(Ndc(ProjectionMatrix(left), {0, 0, -5}).x, 1.0f, 1e-5f);
  EXPECT_NEAR(Ndc(ProjectionMatrix(right), {0, 0, -5}).x, -1.0f, 1e-5f);
}

TEST(WallFrustumTest, TheBezelHidesItsWidthBetweenTiles) {
  const WallLayout wall{2, 1, 300, 200, 40};
  EXPECT_EQ(WallPixels(wall), glm::ivec2(640, 200));
  const Frustum full = SymmetricFrustum(kFov, 640.0f / 200.0f, kNear, kFar);
  const Frustum left = TileFrustum(full, wall, 0, 0), right = TileFrustum(full, wall, 1, 0);
  const float per_pixel = (full.right - full.left) / 640.0f;
  EXPECT_NEAR(right.left - left.right, 40 * per_pixel, 1e-6f);
  EXPECT_NEAR(left.right - left.left, 300 * per_pixel, 1e-6f);
}

TEST(WallFrustumTest, RowZeroIsTheTopRow) {
  const WallLayout wall{1, 2, 400, 300, 0};
  const Frustum full = SymmetricFrustum(kFov, 400.0f / 600.0f, kNear, kFar);
  const Frustum top = TileFrustum(full, wall, 0, 0), bottom = TileFrustum(full, wall, 0, 1);
  EXPECT_FLOAT_EQ(top.top, full.top);
  EXPECT_NEAR(top.bottom, 0.0f, 1e-7f);
  EXPECT_FLOAT_EQ(bottom.bottom, full.bottom);
}

TEST(SessionCameraTest, APoseGoesAndComesBackWithTheSameView) {
  render::Camera camera = render::Camera::LookingAt({10, 1, 1.7f}, {40, -2, 2.5f});
  const client::CameraPose pose = ToCameraPose(camera);
  EXPECT_NEAR(pose.fov_y_deg, 57.29578, 1e-4);
  const render::Camera back = FromCameraPose(pose, kFar);
  EXPECT_EQ(back.position(), camera.position());
  EXPECT_NEAR(glm::distance(back.Forward(), camera.Forward()), 0.0f, 1e-5f);
  EXPECT_FALSE(PoseMoved(pose, ToCameraPose(back)));
  client::CameraPose moved = pose;
  moved.eye_m[0] += 0.01;
  EXPECT_TRUE(PoseMoved(pose, moved));
}

Result<ViewerOptions> Parse(std::vector<std::string_view> args) {
  args.insert(args.begin(), {"--server", "127.0.0.1:7420"});
  return ParseViewerOptions(args);
}

TEST(WallOptionsTest, AWallTileNeedsASessionAndATileInsideTheWall) {
  auto ok = Parse({"--session", "wall", "--wall", "3x2", "--tile", "2,1", "--bezel", "24"});
  ASSERT_TRUE(ok.ok()) << ok.status().ToString();
  EXPECT_EQ(*ok->wall, glm::ivec2(3, 2));
  EXPECT_EQ(ok->tile, glm::ivec2(2, 1));
  EXPECT_EQ(ok->bezel_px, 24);
  EXPECT_FALSE(Parse({"--wall", "3x2", "--tile", "0,0"}).ok());
  EXPECT_FALSE(Parse({"--session", "wall", "--wall", "3x2"}).ok());
  EXPECT_NE(Parse({"--session", "wall", "--wall", "3x2", "--tile", "3,0"}).status().message().find("outside"),
            std::string::npos);
  EXPECT_FALSE(Parse({"--session", "wall", "--wall", "3x2", "--tile", "0,0", "--lead"}).ok());
  EXPECT_FALSE(Parse({"--session", "bad name"}).ok());
  EXPECT_FALSE(Parse({"--lead"}).ok());
  EXPECT_TRUE(Parse({"--session", "s1", "--lead"}).ok());
}

TEST(TourWriterTest, AFlownTourReadsBackWithEqualKeyframes) {
  TourRecorder recorder(25);
  recorder.Add(1000.0, 600.25, {1.1f, -2.3f, 1.7f}, {11.1f, -2.0f, 1.9f});
  recorder.Add(1002.5, 615.5, {20.123456f, 0.3f, 1.7f}, {30.0f, 0.1f, 1.7f});
  recorder.Add(1002.5, 630.0, {40.7f, 1.0f, 2.2f}, {50.0f, 1.0f, 2.0f});  // same instant: one frame later
  testing::TempDir dir("tour-writer");
  const auto path = dir.path() / "sub" / "tour.json";
  ASSERT_TRUE(WriteTour(recorder.tour(), path).ok());
  auto read = ReadTour(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->fps, 25);
  ASSERT_EQ(read->keyframes.size(), 3u);
  EXPECT_DOUBLE_EQ(read->keyframes[1].at_s, 2.5);
  EXPECT_DOUBLE_EQ(read->keyframes[2].at_s, 2.5 + 1.0 / 25);
  for (std::size_t i = 0; i < 3; ++i) {
    const TourKeyframe& a = recorder.tour().keyframes[i];
    const TourKeyframe& b = read->keyframes[i];
    EXPECT_EQ(a.at_s, b.at_s);
    EXPECT_EQ(a.t_s, b.t_s);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.look_at, b.look_at);
  }
  EXPECT_FALSE(WriteTour(Tour{}, dir.path() / "empty.json").ok());
}

TEST(TourWriterTest, WritesTheShortestDigitsThatReadBackToTheFloats) {
  Tour tour;
  tour.keyframes.push_back({0, 600.25, {1.1f, -2.3f, 1.7f}, {11.1f, -2.0f, 1.9f}});
  const std::string text = TourJson(tour);
  EXPECT_NE(text.find("1.1,"), std::string::npos) << text;
  EXPECT_NE(text.find("600.25"), std::string::npos) << text;
  EXPECT_EQ(text.find("0000"), std::string::npos) << text;  // no float widened to its double's digits
  EXPECT_EQ(text.back(), '\n');
}

TEST(ViewpointsTest, SavedViewpointsReadBackAndABadFileIsNamed) {
  Viewpoints saved;
  saved.experiment = "memorial-615b";
  saved.slots[0] = Viewpoint{{5, 0, 1.7f}, {15, 0, 1.7f}, 600};
  saved.slots[8] = Viewpoint{{700.5f, -1.25f, 2}, {650, 0, 1}, 1234.5};
  testing::TempDir dir("viewpoints");
  const auto path = dir.path() / "v.json";
  ASSERT_TRUE(WriteViewpoints(saved, path).ok());
  auto read = ReadViewpoints(path, "memorial-615b");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->experiment, "memorial-615b");
  EXPECT_EQ(read->slots, saved.slots);
  auto none = ReadViewpoints(dir.path() / "absent.json", "x");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->slots[0]);
  auto bad = ParseViewpoints(R"({"experiment": "x", "viewpoints": [{"slot": 10, "position": [0,0,0],
                                 "look_at": [1,0,0], "t_s": 0}]})", "v.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "v.json: viewpoints[0].slot: not a whole number from 1 to 9");
  EXPECT_EQ(DefaultViewpointsFile("e1"), std::filesystem::path("var/viewpoints-e1.json"));
}

}  // namespace
}  // namespace ts::viewer
