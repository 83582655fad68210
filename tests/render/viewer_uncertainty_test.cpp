// The uncertainty view end to end (issue 14): the Memorial Tunnel sample on the real
// tunnelsight-server, the real tunnelsight-viewer rendering offscreen with --uncertainty. A CO
// section along the tunnel's axis, seen side on in the clear air upstream of the fire, is hatched or
// greyed 150 m from the nearest CO analyser and left as it is at an analyser station; the click
// readout names each value's source and its "± error". Under ctest, run with DISPLAY set (Xvfb).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "png_image.h"
#include "sample_server.h"
#include "viewer_run.h"

namespace ts::viewer {
namespace {

namespace fs = std::filesystem;

constexpr double kHotTime = 1200;     // fans push the smoke to +x: the air upstream of the fire is clear
constexpr double kAnalyserX = 320.4;  // CO_209_C/F/H at z = 2.4, 5.7, 7.0 m
constexpr double kFarX = 170;         // 150 m from the stations at 19.2 and 320.4 m

class ViewerUncertaintyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = testing::StartSampleServer(TS_SERVER_BIN, "viewer-uncertainty");
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    server_ = started->release();
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(server_, nullptr) << "the server did not start"; }

  static testing::ViewerRun Viewer(std::vector<std::string> args) {
    args.insert(args.begin(), {TS_VIEWER_BIN, "--server", server_->server.Address(), "--experiment",
                               testing::kSampleExperiment, "--offscreen", "--time", std::to_string(kHotTime)});
    return testing::RunViewerBinary(std::move(args));
  }

  // The CO section y = 0 seen side on from 4 m off the axis at x, 640 x 360, with `more` flags.
  static Result<testing::Png> SideView(const std::string& name, double x, const std::vector<std::string>& more) {
    const fs::path out = server_->temp->path() / (name + ".png");
    const std::string at = std::to_string(x);
    std::vector<std::string> args = {"--size",    "640x360",   "--camera", at + ",-4.2,4", "--look-at",
                                     at + ",0,4", "--section", "y=0,co",   "--out",        out.string()};
    args.insert(args.end(), more.begin(), more.end());
    testing::ViewerRun run = Viewer(args);
    if (run.exit_code != 0) return Status::Internal("viewer exit " + std::to_string(run.exit_code) + ": " + run.output);
    return testing::ReadPng(out);
  }

  // The share of pixels that differ by more than 12 (of 255) in any channel.
  static double ChangedShare(const testing::Png& a, const testing::Png& b) {
    std::size_t changed = 0;
    for (std::size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3) {
      for (int c = 0; c < 3; ++c) {
        if (std::abs(a.rgb[i + c] - b.rgb[i + c]) > 12) {
          ++changed;
          break;
        }
      }
    }
    return a.rgb.empty() ? 0 : static_cast<double>(changed) / static_cast<double>(a.rgb.size() / 3);
  }

  static inline testing::SampleServer* server_ = nullptr;
};

TEST_F(ViewerUncertaintyTest, FarFromAnyAnalyserIsHatchedAtAnAnalyserIsNot) {
  auto far_plain = SideView("far-plain", kFarX, {});
  auto far_hatched = SideView("far-uncertainty", kFarX, {"--uncertainty"});
  auto near_plain = SideView("near-plain", kAnalyserX, {});
  auto near_hatched = SideView("near-uncertainty", kAnalyserX, {"--uncertainty"});
  ASSERT_TRUE(far_plain.ok()) << far_plain.status().ToString();
  ASSERT_TRUE(far_hatched.ok()) << far_hatched.status().ToString();
  ASSERT_TRUE(near_plain.ok()) << near_plain.status().ToString();
  ASSERT_TRUE(near_hatched.ok()) << near_hatched.status().ToString();
  const double far = ChangedShare(*far_plain, *far_hatched);
  const double near = ChangedShare(*near_plain, *near_hatched);
  // Stripes strike 30 % of the pixels where the estimate exceeds the threshold; grey takes all of
  // them beyond 3x. At the analysers the section stays the plain colour scale.
  EXPECT_GT(far, 0.25) << "far " << far << ", near " << near;
  EXPECT_LT(near, 0.03) << "far " << far << ", near " << near;
  // Greyed out far away: the hatched picture is much less saturated than the plain one there.
  auto saturation = [](const glm::dvec3& c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}); };
  EXPECT_LT(saturation(far_hatched->CentreMean()), saturation(far_plain->CentreMean()) - 20.0);
}

// The value after `name ` in the probe line, with its "± error" (NaN when absent) and source.
struct Readout {
  double value = NAN, error = NAN;
  std::string source;
};
Readout ReadoutOf(const std::string& output, const std::string& name) {
  Readout r;
  const std::size_t line = output.find("probe at ");
  if (line == std::string::npos) return r;
  const std::size_t at = output.find(" " + name + " ", line);
  if (at == std::string::npos) return r;
  const char* text = output.c_str() + at + name.size() + 2;
  char unit[16] = {};
  int used = 0;
  if (std::sscanf(text, "%lf %15s%n", &r.value, unit, &used) < 2) return r;
  text += used;
  if (std::sscanf(text, " ± %lf%n", &r.error, &used) == 1) text += used;
  const char* open = std::strchr(text, '(');
  const char* close = open ? std::strchr(open, ')') : nullptr;
  if (open && close) r.source.assign(open + 1, close);
  return r;
}

TEST_F(ViewerUncertaintyTest, ClickReadoutNamesSourcesAndErrors) {
  // A click at the middle of the side view lands on the section, at (x, 0, 4).
  auto click = [](double x, bool uncertainty) {
    std::vector<std::string> args = {"--size",    "640x360",
                                     "--camera",  std::to_string(x) + ",-4.2,4",
                                     "--look-at", std::to_string(x) + ",0,4",
                                     "--section", "y=0,co",
                                     "--click",   "320,180",
                                     "--out",     (server_->temp->path() / "click.png").string()};
    if (uncertainty) args.push_back("--uncertainty");
    return Viewer(args);
  };
  testing::ViewerRun near = click(kAnalyserX, true);
  testing::ViewerRun far = click(kFarX, true);
  testing::ViewerRun plain = click(kAnalyserX, false);
  ASSERT_EQ(near.exit_code, 0) << near.output;
  ASSERT_EQ(far.exit_code, 0) << far.output;
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(near.output.find("probe at 320."), std::string::npos) << near.output;  // on the section
  const Readout near_co = ReadoutOf(near.output, "CO"), far_co = ReadoutOf(far.output, "CO");
  EXPECT_EQ(near_co.source, "measured") << near.output;
  EXPECT_EQ(ReadoutOf(near.output, "temperature").source, "interpolated") << near.output;
  ASSERT_TRUE(std::isfinite(near_co.error)) << near.output;
  ASSERT_TRUE(std::isfinite(far_co.error)) << far.output;
  EXPECT_LT(near_co.error, far_co.error) << near.output << far.output;
  // Without the uncertainty view the same values, without "±".
  const Readout plain_co = ReadoutOf(plain.output, "CO");
  EXPECT_DOUBLE_EQ(plain_co.value, near_co.value) << plain.output;
  EXPECT_TRUE(std::isnan(plain_co.error)) << plain.output;
}

}  // namespace
}  // namespace ts::viewer
