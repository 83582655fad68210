// Wall mode end to end: the real tunnelsight-server with a shared session whose lead (a
// SceneClient here) has paused its clock at a hot time and set the presenter camera, and the real
// tunnelsight-viewer rendering wall tiles offscreen as followers. Two tiles side by side must be one
// full-size render of the same camera and time (no seam); a tile behind a bezel must be the full
// render's part beyond the bezel.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "sample_server.h"
#include "ts/client/scene_client.h"
#include "ts/testing/child_process.h"

namespace ts {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::ChildProcess;

constexpr const char* kExperiment = "memorial-615b";
constexpr const char* kSession = "wall-test";
constexpr double kTime = 1200;  // the fire near 100 MW
constexpr int kW = 320, kH = 180;
// The presenter camera: 60 m upstream of the fire, looking at it, the viewer's own 1 rad field of
// view so that a plain --camera/--look-at render is the same view.
constexpr const char* kEye = "556.65,0.5,1.7";
constexpr const char* kLookAt = "616.65,-0.5,2.2";
constexpr double kFovDeg = 57.295779513082323;

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* At(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

Result<Picture> ReadPicture(const fs::path& path) {
  Picture p;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.width, &p.height, &channels, 3);
  if (data == nullptr) return Status::IoError(path.string() + ": " + stbi_failure_reason());
  p.rgb.assign(data, data + static_cast<std::size_t>(p.width) * p.height * 3);
  stbi_image_free(data);
  return p;
}

// The largest channel difference of pixel (ax, y) of `a` and (bx, y) of `b`.
int Difference(const Picture& a, int ax, const Picture& b, int bx, int y) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.At(ax, y)[c] - b.At(bx, y)[c]));
  return worst;
}

class ViewerWallTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = viewer::testing::StartSampleServer(TS_SERVER_BIN, "viewer-wall");
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    sample_ = started->release();
    port_ = sample_->server.port;
    // The lead: creates the session (paused at the record's start), seeks and sets the camera.
    auto lead = client::SceneClient::Connect("127.0.0.1", port_);
    ASSERT_TRUE(lead.ok()) << lead.status().ToString();
    lead_ = lead->release();
    auto joined = lead_->JoinSession(kSession, kExperiment, /*lead=*/true);
    ASSERT_TRUE(joined.ok()) << joined.status().ToString();
    ASSERT_TRUE(joined->leading);
    auto sought = lead_->SessionPlayback(kSession, client::PlaybackCommand::Seek(kTime));
    ASSERT_TRUE(sought.ok()) << sought.status().ToString();
    ASSERT_FALSE(sought->playing);
    client::CameraPose pose;
    pose.eye_m = {556.65, 0.5, 1.7};
    pose.look_at_m = {616.65, -0.5, 2.2};
    pose.fov_y_deg = kFovDeg;
    auto camera = lead_->SetCamera(kSession, pose);
    ASSERT_TRUE(camera.ok()) << camera.status().ToString();
  }
  static void TearDownTestSuite() {
    delete lead_;
    lead_ = nullptr;
    delete sample_;  // stops the server
    sample_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(sample_, nullptr);
    ASSERT_NE(lead_, nullptr);
  }

  // Runs the viewer offscreen (full quality: every pass at the picture's own resolution) and reads
  // its PNG back.
  static Result<Picture> Render(const std::string& name, const std::string& size, std::vector<std::string> more) {
    const fs::path out = sample_->temp->path() / (name + ".png");
    std::vector<std::string> args = {TS_VIEWER_BIN, "--server", "127.0.0.1:" + std::to_string(port_),
                                     "--experiment", kExperiment, "--offscreen", "--quality", "full",
                                     "--size", size, "--out", out.string()};
    args.insert(args.end(), more.begin(), more.end());
    auto viewer = ChildProcess::Start(args);
    if (!viewer.ok()) return viewer.status();
    auto code = (*viewer)->Wait(120s);
    if (!code.ok()) return code.status();
    if (*code != 0) return Status::Internal(name + ": exit " + std::to_string(*code) + ": " + (*viewer)->output());
    return ReadPicture(out);
  }
  static Result<Picture> Tile(const std::string& name, const std::string& wall, const std::string& tile,
                              int bezel) {
    return Render(name, std::to_string(kW) + "x" + std::to_string(kH),
                  {"--session", kSession, "--wall", wall, "--tile", tile, "--bezel", std::to_string(bezel)});
  }
  static Result<Picture> Full(const std::string& name, int width) {
    return Render(name, std::to_string(width) + "x" + std::to_string(kH),
                  {"--time", std::to_string(kTime), "--camera", kEye, "--look-at", kLookAt});
  }

  static inline viewer::testing::SampleServer* sample_ = nullptr;
  static inline client::SceneClient* lead_ = nullptr;
  static inline std::uint16_t port_ = 0;
};

// Rasterization tolerance: a pixel "differs" when a channel is off by more than 6 levels of 255
// (the two renders round the same clip coordinates through different matrices, and smoke slices
// and particle billboards edge-on can flip a pixel); at most 0.5 % of the pixels may.
constexpr int kLevels = 6;
constexpr double kShare = 0.005;

TEST_F(ViewerWallTest, TwoTilesSideBySideAreTheFullPictureWithoutASeam) {
  auto left = Tile("tile-0-0", "2x1", "0,0", 0);
  ASSERT_TRUE(left.ok()) << left.status().ToString();
  auto right = Tile("tile-1-0", "2x1", "1,0", 0);
  ASSERT_TRUE(right.ok()) << right.status().ToString();
  auto full = Full("full", 2 * kW);
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  ASSERT_EQ(left->width, kW);
  ASSERT_EQ(full->width, 2 * kW);
  int differing = 0, join_differing = 0;
  double join_sum = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < 2 * kW; ++x) {
      const Picture& tile = x < kW ? *left : *right;
      const int d = Difference(tile, x % kW, *full, x, y);
      differing += d > kLevels;
      if (x == kW - 1 || x == kW) {
        join_sum += d;
        join_differing += d > kLevels;
      }
    }
  }
  const double share = static_cast<double>(differing) / (2.0 * kW * kH);
  EXPECT_LE(share, kShare) << differing << " pixels differ by more than " << kLevels << " levels";
  // Along the join (the last column of one tile and the first of the next, both against the full
  // render): no seam, at most two pixels of the 2 x 180 off, and a mean difference under a level.
  EXPECT_LE(join_differing, 2);
  EXPECT_LT(join_sum / (2.0 * kH), 1.0);
  // The picture is a real one (not a cleared target): the two halves differ from each other.
  int halves_differ = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) halves_differ += Difference(*left, x, *right, x, y) > kLevels;
  }
  EXPECT_GT(halves_differ, kW * kH / 10);
}

TEST_F(ViewerWallTest, ATileBehindABezelShowsThePictureBeyondTheBezel) {
  constexpr int kBezel = 40;
  auto right = Tile("bezel-1-0", "2x1", "1,0", kBezel);
  ASSERT_TRUE(right.ok()) << right.status().ToString();
  auto full = Full("full-bezel", 2 * kW + kBezel);
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  auto plain = Tile("plain-1-0", "2x1", "1,0", 0);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  int differing = 0, from_plain = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      differing += Difference(*right, x, *full, kW + kBezel + x, y) > kLevels;
      from_plain += Difference(*right, x, *plain, x, y) > kLevels;
    }
  }
  EXPECT_LE(static_cast<double>(differing) / (kW * kH), kShare);
  // The bezel moved the tile's picture: it is not the tile without one.
  EXPECT_GT(from_plain, kW * kH / 20);
}

}  // namespace
}  // namespace ts
