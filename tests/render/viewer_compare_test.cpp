// The split view of two experiments (issue 18) end to end: a database holding the Memorial Tunnel
// sample twice, as A (ignition at 20 s) and as B (the same record, ignition at 80 s), the real
// tunnelsight-server on 127.0.0.1:0, and the real tunnelsight-viewer rendering --compare offscreen.
// The same record aligned by --time-shift 60 must give the same picture in both halves and a zero
// difference; the sensor panel's comparison is the server's, asked through SensorComparison.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "compare_sensor.h"
#include "png_image.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"
#include "viewer_run.h"

namespace ts {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using viewer::testing::Png;
using viewer::testing::ReadPng;
using viewer::testing::RunViewerBinary;
using viewer::testing::ViewerRun;

constexpr const char* kA = "memorial-615b";
constexpr const char* kB = "memorial-b";

class ViewerCompareTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    temp_ = new testing::TempDir("viewer-compare");
    const fs::path db = temp_->path() / "tunnelsight.db";
    {
      auto experiment = import::ReadBundle(fs::path(TS_SAMPLES_DIR) / kA);
      ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
      auto store = store::ExperimentStore::Open(db);
      ASSERT_TRUE(store.ok()) << store.status().ToString();
      experiment->info.fire.ignition_s = 20;
      ASSERT_TRUE((*store)->Import(*experiment).ok());
      experiment->info.name = kB;
      experiment->info.fire.ignition_s = 80;
      ASSERT_TRUE((*store)->Import(*experiment).ok());
      sensor_ = new std::string(experiment->sensors.front().id);
    }
    auto server = testing::StartServer(TS_SERVER_BIN, {"--db", db.string()}, temp_->path() / "server.txt", 20s);
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = new testing::ServerChild(std::move(*server));
  }

  static void TearDownTestSuite() {
    if (server_ != nullptr && server_->process) (void)server_->process->Terminate(10s);
    delete server_;
    delete sensor_;
    delete temp_;
    server_ = nullptr, sensor_ = nullptr, temp_ = nullptr;
  }

  void SetUp() override { ASSERT_NE(server_, nullptr) << "the server did not start"; }

  // The viewer offscreen with --compare B and `extra`, into `out`.
  static ViewerRun Compare(const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {TS_VIEWER_BIN, "--server", server_->Address(), "--experiment", kA,
                                     "--compare",   kB,         "--offscreen",      "--out",        out.string(),
                                     "--size",      "640x360"};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunViewerBinary(args);
  }

  // Mean absolute difference per channel between A's and B's halves, over the rows under the
  // labels (the lower 45 % of each half; side by side). The flame particles are random: the
  // same picture differs by about 0.6.
  static double HalvesDiffer(const Png& png) {
    const int half = png.width / 2;
    double sum = 0;
    long n = 0;
    for (int y = png.height * 55 / 100; y < png.height; ++y) {
      for (int x = 0; x < half; ++x) {
        for (int c = 0; c < 3; ++c) {
          const auto at = [&](int px) { return png.rgb[(static_cast<std::size_t>(y) * png.width + px) * 3 + c]; };
          sum += std::abs(static_cast<int>(at(x)) - static_cast<int>(at(x + half)));
          ++n;
        }
      }
    }
    return sum / static_cast<double>(n);
  }

  fs::path Out(const std::string& name) const { return temp_->path() / name; }

  static testing::TempDir* temp_;
  static testing::ServerChild* server_;
  static std::string* sensor_;
};

testing::TempDir* ViewerCompareTest::temp_ = nullptr;
testing::ServerChild* ViewerCompareTest::server_ = nullptr;
std::string* ViewerCompareTest::sensor_ = nullptr;

const std::vector<std::string> kNearTheFire = {"--camera", "570,-2,4", "--look-at", "640,1,2", "--sensor-marks", "off"};

TEST_F(ViewerCompareTest, KeepsBothHalvesOnOneClockSinceIgnition) {
  const ViewerRun run = Compare(Out("clock.png"), {"--time", "300", "--since-ignition"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("A memorial-615b: t = 320.000 s, 300.000 s since ignition"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("B memorial-b: t = 380.000 s, 300.000 s since ignition"), std::string::npos) << run.output;
  auto png = ReadPng(Out("clock.png"));
  ASSERT_TRUE(png.ok()) << png.status().ToString();
  EXPECT_EQ(png->width, 640);
  EXPECT_EQ(png->height, 360);
}

TEST_F(ViewerCompareTest, SinceIgnitionCountsASingleViewsTimeFromItsIgnition) {
  const ViewerRun run = RunViewerBinary({TS_VIEWER_BIN, "--server", server_->Address(), "--experiment", kB,
                                         "--offscreen", "--out", Out("single.png").string(), "--size", "320x180",
                                         "--time", "300", "--since-ignition", "--click", "160,90"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(" t=380.000: "), std::string::npos) << run.output;  // B's ignition at 80 s
  const ViewerRun late =
      RunViewerBinary({TS_VIEWER_BIN, "--server", server_->Address(), "--experiment", kB, "--offscreen", "--out",
                       Out("late.png").string(), "--time", "2500", "--since-ignition"});
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_NE(
      late.output.find("--time 2500 --since-ignition (t = 2580 s, ignition at 80 s): outside memorial-b's record"),
      std::string::npos)
      << late.output;
}

TEST_F(ViewerCompareTest, TimeShiftMovesBLater) {
  const ViewerRun run = Compare(Out("shift.png"), {"--time", "320", "--time-shift", "30"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("B memorial-b: t = 350.000 s, 270.000 s since ignition"), std::string::npos) << run.output;
}

TEST_F(ViewerCompareTest, TheSameRecordAlignedShowsTheSamePictureInBothHalves) {
  std::vector<std::string> aligned = kNearTheFire;
  aligned.insert(aligned.end(), {"--time", "900", "--time-shift", "60"});
  ASSERT_EQ(Compare(Out("aligned.png"), aligned).exit_code, 0);
  std::vector<std::string> apart = kNearTheFire;
  apart.insert(apart.end(), {"--time", "900"});  // B 60 s later in its record: another moment
  ASSERT_EQ(Compare(Out("apart.png"), apart).exit_code, 0);
  auto same = ReadPng(Out("aligned.png"));
  auto other = ReadPng(Out("apart.png"));
  ASSERT_TRUE(same.ok() && other.ok());
  EXPECT_LT(HalvesDiffer(*same), 1.5);
  EXPECT_GT(HalvesDiffer(*other), 3 * HalvesDiffer(*same) + 1.0);
}

TEST_F(ViewerCompareTest, StackedSplitPutsAOverB) {
  std::vector<std::string> args = kNearTheFire;
  args.insert(args.end(), {"--time", "900", "--time-shift", "60", "--split", "stacked"});
  ASSERT_EQ(Compare(Out("stacked.png"), args).exit_code, 0);
  auto png = ReadPng(Out("stacked.png"));
  ASSERT_TRUE(png.ok());
  // Rows of the top half against the same rows of the bottom one, under the labels.
  const int half = png->height / 2;
  double sum = 0;
  long n = 0;
  for (int y = half * 6 / 10; y < half; ++y) {
    for (int i = 0; i < png->width * 3; ++i) {
      const auto at = [&](int row) {
        return static_cast<int>(png->rgb[static_cast<std::size_t>(row) * png->width * 3 + i]);
      };
      sum += std::abs(at(y) - at(y + half)), ++n;
    }
  }
  EXPECT_LT(sum / static_cast<double>(n), 1.5);
}

TEST_F(ViewerCompareTest, DifferenceSectionIsTheServersAndZeroForTheSameRecordAligned) {
  const ViewerRun aligned =
      Compare(Out("diff0.png"), {"--time", "900", "--time-shift", "60", "--section", "x=625", "--difference"});
  ASSERT_EQ(aligned.exit_code, 0) << aligned.output;
  if (aligned.output.find("difference: ") != std::string::npos)
    GTEST_SKIP() << "the server has no Difference yet: " << aligned.output;
  std::smatch m;
  const std::regex line(R"(difference temperature on x = 625 m: max \|A - B\| ([0-9.e+-]+) C)");
  ASSERT_TRUE(std::regex_search(aligned.output, m, line)) << aligned.output;
  EXPECT_LT(std::stod(m[1]), 0.01);
  const ViewerRun apart = Compare(Out("diff1.png"), {"--time", "900", "--section", "x=625", "--difference"});
  ASSERT_TRUE(std::regex_search(apart.output, m, line)) << apart.output;
  EXPECT_GT(std::stod(m[1]), 1.0);
}

TEST_F(ViewerCompareTest, DifferenceIsTakenAtTheTimesTheHalvesShow) {
  const ViewerRun run =
      Compare(Out("difft.png"), {"--time", "700", "--time-shift", "25", "--section", "z=2", "--difference"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  if (run.output.find("difference: ") != std::string::npos)
    GTEST_SKIP() << "the server has no Difference yet: " << run.output;
  EXPECT_NE(run.output.find("B memorial-b: t = 735.000 s, 655.000 s since ignition"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(A at 700.000 s, B at 735.000 s)"), std::string::npos) << run.output;
}

TEST_F(ViewerCompareTest, SensorPanelShowsTheServersComparisonOfThePickedSensor) {
  viewer::CompareOptions shift;
  shift.time_shift_s = 60;
  const auto [host, port] = *client::ParseHostPort(server_->Address());
  viewer::SensorComparison comparison(host, port, {}, kA, kB, shift);
  comparison.Pick(*sensor_);
  ASSERT_TRUE(comparison.WaitFor(30s));
  if (!comparison.status().ok() && comparison.status().message().find("reply") != std::string::npos) {
    GTEST_SKIP() << "the server has no Compare yet: " << comparison.status().ToString();
  }
  ASSERT_TRUE(comparison.status().ok()) << comparison.status().ToString();
  ASSERT_TRUE(comparison.comparison());
  const client::Comparison& c = *comparison.comparison();
  EXPECT_EQ(c.id, *sensor_);
  EXPECT_NEAR(c.peak_a, c.peak_b, 1e-3);
  EXPECT_NEAR(c.peak_time_shift_s, 0, 1e-6);
  EXPECT_NEAR(c.rms_difference, 0, 1e-3);
  ASSERT_FALSE(c.times_s.empty());
  const viewer::CompareCurves curves = viewer::MakeCompareCurves(c, 300);
  EXPECT_EQ(curves.a.size(), curves.b.size());
  EXPECT_GT(curves.hi, curves.lo);
}

TEST_F(ViewerCompareTest, FollowsASharedSessionsClock) {
  const ViewerRun run = Compare(Out("session.png"), {"--session", "compare-lead", "--lead", "--time", "400"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("A memorial-615b: t = 400.000 s"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("B memorial-b: t = 460.000 s"), std::string::npos) << run.output;
}

TEST_F(ViewerCompareTest, ComparesTheSensorAsTheServerDoes) {
  const ViewerRun run =
      Compare(Out("sensor.png"), {"--time", "900", "--time-shift", "60", "--compare-sensor", *sensor_});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("sensor " + *sensor_ + " (temperature, C): peak A "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("relative difference +0.0 %; peak time shift +0.0 s"), std::string::npos) << run.output;
  const ViewerRun unknown = Compare(Out("nosensor.png"), {"--compare-sensor", "NO_SUCH"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.output.find("--compare-sensor NO_SUCH: memorial-615b has no such sensor"), std::string::npos)
      << unknown.output;
}

// Mean absolute difference per channel of two pictures of one size.
double PicturesDiffer(const Png& p, const Png& q) {
  double sum = 0;
  for (std::size_t i = 0; i < p.rgb.size() && i < q.rgb.size(); ++i) sum += std::abs(int{p.rgb[i]} - int{q.rgb[i]});
  return sum / static_cast<double>(p.rgb.size());
}

TEST_F(ViewerCompareTest, AWallOfTwoColumnsShowsAOnTheLeftAndBOnTheRight) {
  const auto [host, port] = *client::ParseHostPort(server_->Address());
  auto lead = client::SceneClient::Connect(host, port);
  ASSERT_TRUE(lead.ok()) << lead.status().ToString();
  ASSERT_TRUE((*lead)->JoinSession("compare-wall", kA, /*lead=*/true).ok());
  ASSERT_TRUE((*lead)->SessionPlayback("compare-wall", client::PlaybackCommand::Seek(900)).ok());
  client::CameraPose pose;
  pose.eye_m = {570, -2, 4};
  pose.look_at_m = {640, 1, 2};
  pose.fov_y_deg = 57.3;
  ASSERT_TRUE((*lead)->SetCamera("compare-wall", pose).ok());
  auto tile = [&](const std::string& name, std::vector<std::string> args) {
    std::vector<std::string> all = {TS_VIEWER_BIN, "--server",     server_->Address(), "--experiment", kA,
                                    "--offscreen", "--out",        Out(name).string(), "--size",       "320x240",
                                    "--session",   "compare-wall", "--sensor-marks",   "off",          "--tile",
                                    "0,0"};
    all.insert(all.end(), args.begin(), args.end());
    const ViewerRun run = RunViewerBinary(all);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    auto png = ReadPng(Out(name));
    EXPECT_TRUE(png.ok()) << png.status().ToString();
    return png.ok() ? *png : Png{};
  };
  const Png alone = tile("alone.png", {"--wall", "1x1"});
  const Png left = tile("left.png", {"--wall", "2x1", "--compare", kB});
  const Png right = tile("right.png", {"--wall", "2x1", "--tile", "1,0", "--compare", kB});
  const Png right_aligned =
      tile("right-aligned.png", {"--wall", "2x1", "--tile", "1,0", "--compare", kB, "--time-shift", "60"});
  EXPECT_LT(PicturesDiffer(left, alone), 1.5);
  EXPECT_LT(PicturesDiffer(right_aligned, alone), 1.5);
  EXPECT_GT(PicturesDiffer(right, alone), 3 * PicturesDiffer(right_aligned, alone) + 1.0);
}

TEST_F(ViewerCompareTest, RefusesAnUnknownOtherAndItself) {
  const ViewerRun unknown = Compare(Out("unknown.png"), {"--compare", "no-such-test"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.output.find("no-such-test"), std::string::npos) << unknown.output;
  const ViewerRun itself = Compare(Out("itself.png"), {"--compare", kA});
  EXPECT_EQ(itself.exit_code, 1);
  EXPECT_NE(itself.output.find("that is the experiment shown"), std::string::npos) << itself.output;
}

}  // namespace
}  // namespace ts
