// The analysis panels end to end (issue 18): the Memorial Tunnel sample on the real
// tunnelsight-server, the real tunnelsight-viewer rendering offscreen with --front, --front-out and
// --click --history-out. The files hold exactly the server's numbers (the same requests asked
// through the client library), and the panels are drawn over the frame where they belong. Under
// ctest, run with DISPLAY set (Xvfb).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "png_image.h"
#include "sample_server.h"
#include "ts/client/analysis_csv.h"
#include "ts/client/client.h"
#include "viewer_run.h"
#include "xt_axes.h"
#include "xt_option.h"
#include "xt_place.h"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

constexpr double kTime = 900;
constexpr int kWidth = 960, kHeight = 540;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class ViewerXtTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = testing::StartSampleServer(TS_SERVER_BIN, "viewer-xt");
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    server_ = started->release();
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(server_, nullptr) << "the server did not start"; }

  static fs::path Path(const std::string& name) { return server_->temp->path() / name; }

  // The viewer offscreen at kTime, kWidth x kHeight, looking downstream at the fire from 560 m.
  static testing::ViewerRun Viewer(const std::string& out, std::vector<std::string> more) {
    std::vector<std::string> args = {TS_VIEWER_BIN,
                                     "--server",
                                     server_->server.Address(),
                                     "--experiment",
                                     testing::kSampleExperiment,
                                     "--offscreen",
                                     "--time",
                                     std::to_string(kTime),
                                     "--size",
                                     std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                     "--camera",
                                     "560,0,2",
                                     "--look-at",
                                     "615,0,3",
                                     "--out",
                                     Path(out).string()};
    args.insert(args.end(), more.begin(), more.end());
    return testing::RunViewerBinary(std::move(args));
  }

  static std::unique_ptr<client::Client> Connect() {
    auto client = client::Client::Connect("127.0.0.1", server_->server.port);
    EXPECT_TRUE(client.ok()) << client.status().ToString();
    return client.ok() ? std::move(*client) : nullptr;
  }

  static inline testing::SampleServer* server_ = nullptr;
};

TEST_F(ViewerXtTest, FrontOutWritesThePanelAndTheServersFrontAsCsv) {
  const testing::ViewerRun run =
      Viewer("front-frame.png", {"--front", "temperature:50", "--front-out", Path("front").string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto client = Connect();
  ASSERT_NE(client, nullptr);
  FrontOption option;
  auto front = client->Front(FrontRequestOf(testing::kSampleExperiment, option));
  ASSERT_TRUE(front.ok()) << front.status().ToString();
  // The sample is lit at its first sample, 0 s.
  EXPECT_EQ(ReadText(Path("front.csv")), client::FrontCsv(*front, 0));
  EXPECT_EQ(ReadText(Path("front-arrivals.csv")), client::ArrivalsCsv(*front, 0));
  EXPECT_EQ(Lines(ReadText(Path("front.csv"))).size(), front->times_s.size() + 1);
  auto panel = testing::ReadPng(Path("front.png"));
  ASSERT_TRUE(panel.ok()) << panel.status().ToString();
  EXPECT_EQ(panel->width, 960);
  EXPECT_EQ(panel->height, 540);
  EXPECT_NE(run.output.find("front temperature 50 °C front"), std::string::npos) << run.output;
}

TEST_F(ViewerXtTest, FrontPanelCoversTheFramesBottomOnly) {
  const testing::ViewerRun plain = Viewer("plain.png", {});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const testing::ViewerRun with = Viewer("with-front.png", {"--front", "temperature:50"});
  ASSERT_EQ(with.exit_code, 0) << with.output;
  auto a = testing::ReadPng(Path("plain.png")), b = testing::ReadPng(Path("with-front.png"));
  ASSERT_TRUE(a.ok() && b.ok());
  const PanelBox box = PlaceOffscreenAnalysis(kWidth, kHeight, true, false, 1, false).front;
  auto differs = [&](int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 3;
    return std::abs(a->rgb[i] - b->rgb[i]) + std::abs(a->rgb[i + 1] - b->rgb[i + 1]) +
               std::abs(a->rgb[i + 2] - b->rgb[i + 2]) >
           12;
  };
  std::size_t inside = 0, inside_changed = 0, outside = 0, outside_changed = 0;
  for (int y = 0; y < kHeight; y += 2) {
    for (int x = 0; x < kWidth; x += 2) {
      const bool in = x >= box.x && x < box.x + box.w && y >= box.y && y < box.y + box.h;
      (in ? inside : outside) += 1;
      if (differs(x, y)) (in ? inside_changed : outside_changed) += 1;
    }
  }
  EXPECT_GT(static_cast<double>(inside_changed) / static_cast<double>(inside), 0.6);
  EXPECT_LT(static_cast<double>(outside_changed) / static_cast<double>(outside), 0.01);
  // The panel's own background at its top left corner.
  const std::size_t corner = (static_cast<std::size_t>(box.y + 2) * kWidth + static_cast<std::size_t>(box.x + 2)) * 3;
  EXPECT_EQ(b->rgb[corner], plot_colours::kBackground.r);
  EXPECT_EQ(b->rgb[corner + 2], plot_colours::kBackground.b);
}

TEST_F(ViewerXtTest, HistoryOutWritesTheClickedPointsHistoryWithUnits) {
  const testing::ViewerRun run =
      Viewer("history-frame.png", {"--click", "480,220", "--history-out", Path("history.csv").string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<std::string> lines = Lines(ReadText(Path("history.csv")));
  ASSERT_GT(lines.size(), 10u);
  EXPECT_EQ(lines[0].rfind("time_s,since_ignition_s,temperature_C,", 0), 0u) << lines[0];
  // The clicked point as the viewer reported it (mm), asked again through the client library.
  const std::size_t at = run.output.find("history at ");
  ASSERT_NE(at, std::string::npos) << run.output;
  std::array<double, 3> p{};
  ASSERT_EQ(std::sscanf(run.output.c_str() + at, "history at %lf,%lf,%lf", &p[0], &p[1], &p[2]), 3) << run.output;
  auto client = Connect();
  ASSERT_NE(client, nullptr);
  client::HistoryRequest request = HistoryRequestAt(testing::kSampleExperiment, p);
  request.fields = {"temperature"};
  auto history = client->History(request);
  ASSERT_TRUE(history.ok()) << history.status().ToString();
  ASSERT_EQ(lines.size(), history->times_s.size() + 1);
  for (std::size_t t = 1; t < lines.size(); t += 7) {
    double time_s = 0, since_ignition_s = 0, temperature = 0;
    ASSERT_EQ(std::sscanf(lines[t].c_str(), "%lf,%lf,%lf", &time_s, &since_ignition_s, &temperature), 3) << lines[t];
    EXPECT_DOUBLE_EQ(time_s, history->times_s[t - 1]);
    EXPECT_DOUBLE_EQ(since_ignition_s, time_s);  // the sample is lit at 0 s
    EXPECT_NEAR(temperature, history->fields[0].values[t - 1], 0.5) << "t = " << time_s;
  }
  // Its plot over the frame's bottom right corner.
  auto frame = testing::ReadPng(Path("history-frame.png"));
  ASSERT_TRUE(frame.ok());
  const PanelBox box = PlaceOffscreenAnalysis(kWidth, kHeight, false, true, 1, false).history;
  const std::size_t corner = (static_cast<std::size_t>(box.y + 2) * kWidth + static_cast<std::size_t>(box.x + 2)) * 3;
  EXPECT_EQ(frame->rgb[corner], plot_colours::kBackground.r);
}

TEST_F(ViewerXtTest, HistoryOutNeedsAClick) {
  const testing::ViewerRun run = Viewer("refused.png", {"--history-out", Path("refused.csv").string()});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--history-out needs --click"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace ts::viewer
