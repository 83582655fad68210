#include "experiment_checks.h"

#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

client::ExperimentMetadata Tunnel(double length, double width, double height, double end_s) {
  client::ExperimentMetadata m;
  m.name = "t";
  m.tunnel_size_m = {length, width, height};
  m.start_time_s = 0;
  m.end_time_s = end_s;
  return m;
}

ViewerOptions Parse(std::vector<std::string_view> args) {
  args.insert(args.begin(), {"--server", "h:1"});
  auto o = ParseViewerOptions(args);
  EXPECT_TRUE(o.ok()) << o.status().ToString();
  return o.ok() ? *o : ViewerOptions{};
}

bool OneLine(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

TEST(ExperimentChecksTest, ASectionBeyondTheTunnelNamesTheOptionAndTheRange) {
  const auto check = CheckAgainstExperiment(Parse({"--section", "x=3000"}), Tunnel(853.44, 8.8, 7.9, 1800));
  EXPECT_EQ(check.error, "--section x=3000: outside t's tunnel, x from 0 to 853.44 m");
  EXPECT_FALSE(check.usable.section.has_value());
}

TEST(ExperimentChecksTest, SectionsAcrossAndLevelAreCheckedOnTheirOwnAxes) {
  const auto m = Tunnel(10, 0.4, 0.3, 120);
  const auto across = CheckAgainstExperiment(Parse({"--section", "y=0.3"}), m);
  EXPECT_EQ(across.error, "--section y=0.3: outside t's tunnel, y from -0.2 to 0.2 m");
  const auto level = CheckAgainstExperiment(Parse({"--section", "z=1.7,co"}), m);
  EXPECT_EQ(level.error, "--section z=1.7: outside t's tunnel, z from 0 to 0.3 m");
  EXPECT_TRUE(CheckAgainstExperiment(Parse({"--section", "z=0.15"}), m).error.empty());
}

TEST(ExperimentChecksTest, ATimePastTheRecordNamesTheOptionAndTheRecord) {
  const auto check = CheckAgainstExperiment(Parse({"--time", "500"}), Tunnel(10, 0.4, 0.3, 120));
  EXPECT_EQ(check.error, "--time 500: outside t's record, 0 to 120 s");
  EXPECT_FALSE(check.usable.time_s.has_value());  // the window goes on from the start
  EXPECT_TRUE(OneLine(check.error));
  EXPECT_FALSE(CheckAgainstExperiment(Parse({"--time", "-1"}), Tunnel(10, 0.4, 0.3, 120)).error.empty());
}

TEST(ExperimentChecksTest, EveryBrokenRangeIsSaidOnTheOneLine) {
  const auto check =
      CheckAgainstExperiment(Parse({"--time", "500", "--section", "x=3000"}), Tunnel(10, 0.4, 0.3, 120));
  EXPECT_EQ(check.error,
            "--time 500: outside t's record, 0 to 120 s; --section x=3000: outside t's tunnel, x from 0 to 10 m");
  EXPECT_FALSE(check.usable.time_s.has_value());
  EXPECT_FALSE(check.usable.section.has_value());
}

TEST(ExperimentChecksTest, OptionsInsideTheExperimentPassUnchanged) {
  const auto check =
      CheckAgainstExperiment(Parse({"--time", "120", "--section", "x=10,extinction"}), Tunnel(10, 0.4, 0.3, 120));
  EXPECT_TRUE(check.error.empty()) << check.error;
  EXPECT_EQ(check.usable.time_s, 120.0);
  ASSERT_TRUE(check.usable.section.has_value());
  EXPECT_EQ(check.usable.section->field, "extinction");
}

}  // namespace
}  // namespace ts::viewer
