// The split view's pure parts (issue 18): the one clock on time since ignition, the one camera
// mapped by fractions or Froude, B's clock following A's, the halves and the wall's halves, the
// difference section's scale, plane and throttle, and the command line. No server, no GL.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "compare_camera.h"
#include "compare_clock.h"
#include "compare_follow.h"
#include "compare_layout.h"
#include "compare_wall.h"
#include "difference_request.h"
#include "difference_scale.h"
#include "experiment_checks.h"
#include "options.h"
#include "scale_text.h"

namespace ts::viewer {
namespace {

client::ExperimentMetadata Experiment(std::string name, double ignition_s, double scale_factor,
                                      std::array<double, 3> size) {
  client::ExperimentMetadata m;
  m.name = std::move(name);
  m.ignition_s = ignition_s;
  m.scale_factor = scale_factor;
  m.tunnel_size_m = size;
  m.start_time_s = 0;
  m.end_time_s = 1000;
  return m;
}

const client::ExperimentMetadata kFull = Experiment("full", 20, 1, {800, 8, 6});
const client::ExperimentMetadata kModel = Experiment("model", 5, 10, {80, 0.8, 0.6});

Result<ViewerOptions> Parse(std::vector<std::string_view> args) {
  args.insert(args.begin(), {"--server", "127.0.0.1:7420"});
  return ParseViewerOptions(args);
}

TEST(CompareClockTest, KeepsBAtTheSameTimeSinceIgnition) {
  const CompareClock clock = MakeCompareClock(kFull, Experiment("b", 80, 1, {800, 8, 6}), {});
  EXPECT_DOUBLE_EQ(clock.TimeB(320), 380);
  EXPECT_DOUBLE_EQ(clock.SinceIgnitionB(clock.TimeB(320)), clock.SinceIgnitionA(320));
}

TEST(CompareClockTest, FroudeRunsAModelsClockFaster) {
  CompareOptions froude;
  froude.froude = true;
  const CompareClock clock = MakeCompareClock(kFull, kModel, froude);
  EXPECT_NEAR(clock.time_scale, 1 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(clock.TimeB(20 + 316.227766), 5 + 100, 1e-4);
}

TEST(CompareClockTest, TimeShiftMovesBLater) {
  CompareOptions shifted;
  shifted.time_shift_s = 30;
  const CompareClock clock = MakeCompareClock(kFull, kFull, shifted);
  EXPECT_DOUBLE_EQ(clock.TimeB(500), 470);
}

TEST(CompareClockTest, TimeShiftCountsOnAsClockBeforeFroudeScaling) {
  CompareOptions both;
  both.froude = true;
  both.time_shift_s = 10;
  const CompareClock clock = MakeCompareClock(kFull, kModel, both);
  EXPECT_NEAR(clock.TimeB(20 + 910), 5 + 900 / std::sqrt(10.0), 1e-9);
}

TEST(CompareClockTest, HoldsBAtItsRecordsEndsAndSaysSo) {
  const CompareClock clock = MakeCompareClock(kFull, Experiment("late", 200, 1, {800, 8, 6}), {});
  EXPECT_DOUBLE_EQ(clock.ShownTimeB(900), 1000);
  EXPECT_EQ(clock.OutsideNote(900), "B's record ended 80.0 s ago");
  EXPECT_EQ(clock.OutsideNote(500), "");
}

TEST(CompareCameraTest, FractionMappingKeepsTheFractionOfEachTunnel) {
  const CompareSpace space = MakeCompareSpace(kFull, Experiment("wide", 0, 1, {400, 12, 9}), {});
  const glm::dvec3 b = space.ToB({600, 2, 3});
  EXPECT_DOUBLE_EQ(b.x, 300);
  EXPECT_DOUBLE_EQ(b.y, 3);
  EXPECT_DOUBLE_EQ(b.z, 4.5);
  EXPECT_DOUBLE_EQ(space.ToA(b).x, 600);
}

TEST(CompareCameraTest, FroudeMappingShrinksEveryAxisByTheScaleRatio) {
  CompareOptions froude;
  froude.froude = true;
  const CompareSpace space = MakeCompareSpace(kFull, kModel, froude);
  const glm::dvec3 b = space.ToB({600, 2, 3});
  EXPECT_DOUBLE_EQ(b.x, 60);
  EXPECT_DOUBLE_EQ(b.y, 0.2);
  EXPECT_DOUBLE_EQ(b.z, 0.3);
}

TEST(CompareCameraTest, BLooksTheSameWayAsA) {
  const CompareSpace space = MakeCompareSpace(kFull, Experiment("wide", 0, 1, {400, 12, 9}), {});
  client::CameraPose a;
  a.eye_m = {100, 0, 2};
  a.look_at_m = {110, 1, 3};
  a.fov_y_deg = 40;
  const client::CameraPose b = MapPoseToB(a, space);
  EXPECT_DOUBLE_EQ(b.eye_m[0], 50);
  const glm::dvec3 da(10, 1, 1),
      db(b.look_at_m[0] - b.eye_m[0], b.look_at_m[1] - b.eye_m[1], b.look_at_m[2] - b.eye_m[2]);
  EXPECT_NEAR(glm::length(glm::cross(glm::normalize(da), glm::normalize(db))), 0, 1e-12);
  EXPECT_EQ(b.fov_y_deg, 40);
}

TEST(CompareCameraTest, SectionPlaneMapsIntoB) {
  const CompareSpace space = MakeCompareSpace(kFull, Experiment("short", 0, 1, {400, 8, 6}), {});
  EXPECT_DOUBLE_EQ(space.AxisToB(0, 616), 308);
  EXPECT_DOUBLE_EQ(space.AxisToB(2, 1.7), 1.7);
}

TEST(CompareFollowTest, PlaysBWithAAtTheScaledSpeed) {
  FollowInput in;
  in.a_playing = true;
  in.a_speed = 4;
  in.time_scale = 0.5;
  in.b_now_s = in.t_b_s = 100;
  const auto commands = FollowCommands(in);
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0].kind, client::PlaybackCommand::Kind::kSpeed);
  EXPECT_DOUBLE_EQ(commands[0].value, 2);
  EXPECT_EQ(commands[1].kind, client::PlaybackCommand::Kind::kPlay);
}

TEST(CompareFollowTest, SeeksBOnlyWhenItDriftedPastTheTolerance) {
  FollowInput in;
  in.b_now_s = 100.2;
  in.t_b_s = 100;
  in.tolerance_s = 0.5;
  EXPECT_TRUE(FollowCommands(in).empty());
  in.b_now_s = 101;
  const auto commands = FollowCommands(in);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, client::PlaybackCommand::Kind::kSeek);
  EXPECT_DOUBLE_EQ(commands[0].value, 100);
}

TEST(CompareFollowTest, PausesBOutsideItsRecord) {
  FollowInput in;
  in.b.playing = true;
  in.a_playing = true;
  in.b_inside = false;
  const auto commands = FollowCommands(in);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, client::PlaybackCommand::Kind::kPause);
}

TEST(CompareLayoutTest, HalvesCoverThePictureWithoutOverlap) {
  const SplitBoxes side = SplitPicture(1281, 720, CompareSplit::kSide);
  EXPECT_EQ(side.a.width + side.b.width, 1281);
  EXPECT_EQ(side.b.x, side.a.width);
  const SplitBoxes stacked = SplitPicture(1280, 721, CompareSplit::kStacked);
  EXPECT_EQ(stacked.a.height + stacked.b.height, 721);
  EXPECT_EQ(stacked.b.y, stacked.a.height);
  EXPECT_EQ(stacked.b.width, 1280);
}

TEST(CompareWallTest, LeftColumnsShowAAndRightColumnsB) {
  const WallLayout wall{4, 2, 640, 360, 10};
  const CompareWallTile left = CompareTileOf(wall, 1, 1, CompareSplit::kSide);
  EXPECT_EQ(left.shows, CompareWallTile::Shows::kA);
  EXPECT_EQ(left.wall.cols, 2);
  EXPECT_EQ(left.col, 1);
  const CompareWallTile right = CompareTileOf(wall, 2, 0, CompareSplit::kSide);
  EXPECT_EQ(right.shows, CompareWallTile::Shows::kB);
  EXPECT_EQ(right.col, 0);
  EXPECT_EQ(CompareTileOf(WallLayout{1, 2, 640, 360, 0}, 0, 0, CompareSplit::kSide).shows,
            CompareWallTile::Shows::kSplit);
  EXPECT_EQ(CompareTileOf(wall, 3, 1, CompareSplit::kStacked).shows, CompareWallTile::Shows::kB);
}

TEST(DifferenceScaleTest, DivergesFromWhiteToBlueAndRed) {
  const glm::vec3 zero = DivergingColour(0), cold = DivergingColour(-1), hot = DivergingColour(1);
  EXPECT_GT(zero.r, 0.9f);
  EXPECT_GT(zero.b, 0.9f);
  EXPECT_GT(cold.b, cold.r);
  EXPECT_GT(hot.r, hot.b);
  EXPECT_EQ(DivergingColour(2), hot);  // clamped
}

TEST(DifferenceScaleTest, LimitIsARoundValueAtOrAboveTheLargestDifference) {
  EXPECT_DOUBLE_EQ(DifferenceLimit(37.8), 50);
  EXPECT_DOUBLE_EQ(DifferenceLimit(2.1), 2.5);
  EXPECT_DOUBLE_EQ(DifferenceLimit(100), 100);
  EXPECT_DOUBLE_EQ(DifferenceLimit(0), 1);
  EXPECT_EQ(DifferenceTicks(50), (std::vector<double>{-50, -25, 0, 25, 50}));
  EXPECT_EQ(TickText(25), "+25");
}

TEST(DifferenceScaleTest, LabelsTemperatureInDegrees) {
  const DifferenceLabel label = LabelOf("temperature", "C");
  EXPECT_EQ(label.symbol, "T");
  EXPECT_EQ(label.unit, "\u00b0C");
  EXPECT_EQ(LabelOf("co", "ppm").symbol, "CO");
}

TEST(DifferenceScaleTest, PlaneOfAnXSectionRunsAcrossAndUp) {
  client::DifferenceResult r;
  r.grid.nx = 1, r.grid.ny = 3, r.grid.nz = 2;
  r.grid.origin_m = {600, -4, 0};
  r.grid.spacing_m = {0, 4, 6};
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 2; ++k) r.difference.push_back(static_cast<float>(10 * j + k));
  }
  auto plane = ToDifferencePlane(r, 'x');
  ASSERT_TRUE(plane.ok()) << plane.status().ToString();
  EXPECT_EQ(plane->nu, 3);
  EXPECT_EQ(plane->nv, 2);
  EXPECT_EQ(plane->u_axis, 'y');
  EXPECT_EQ(plane->values[1 * 3 + 2], 21.0f);  // v = 1 (z 6 m), u = 2 (y 4 m)
  EXPECT_FALSE(ToDifferencePlane(r, 'z').ok());
}

TEST(DifferenceRequestTest, AsksAgainForANewPlaneAtOnceAndForTimeOnlyWhenThrottled) {
  const SectionOption section{0, 616, "temperature"};
  const client::DifferenceRequest first = MakeDifferenceRequest("a", "b", section, 300, {}, kFull.tunnel_size_m);
  EXPECT_EQ(first.axis, 'x');
  EXPECT_EQ(first.nu, 64);
  EXPECT_TRUE(DifferenceDue(std::nullopt, first, 0, 1));
  client::DifferenceRequest later = first;
  later.since_ignition_s = 310;
  EXPECT_FALSE(DifferenceDue(first, later, 0.1, 1));
  EXPECT_TRUE(DifferenceDue(first, later, kDifferenceEvery, 1));
  client::DifferenceRequest moved = first;
  moved.position_m = 620;
  EXPECT_TRUE(DifferenceDue(first, moved, 0.0, 1));
}

TEST(CompareOptionsTest, ReadsTheSplitViewsOptions) {
  auto o = Parse({"--compare", "other", "--split", "stacked", "--froude", "--time-shift", "12.5"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->compare.other, "other");
  EXPECT_EQ(o->compare.split, CompareSplit::kStacked);
  EXPECT_TRUE(o->compare.froude);
  EXPECT_DOUBLE_EQ(o->compare.time_shift_s, 12.5);
}

TEST(CompareOptionsTest, RefusesItsOptionsWithoutCompare) {
  EXPECT_EQ(Parse({"--split", "side"}).status().message(), "--split needs --compare OTHER");
  EXPECT_EQ(Parse({"--froude"}).status().message(), "--froude needs --compare OTHER");
  EXPECT_EQ(Parse({"--compare", "b", "--difference"}).status().message(),
            "--difference needs --section (the difference is taken on its plane)");
  EXPECT_FALSE(Parse({"--compare", "b", "--split", "diagonal"}).ok());
  EXPECT_EQ(Parse({"--compare", "b", "--front", "temperature:50"}).status().message(),
            "--compare: not with --front or --front-out (the x–t panel shows one experiment)");
}

TEST(SinceIgnitionTest, CountsTheTimeFromTheIgnition) {
  auto o = Parse({"--time", "300", "--since-ignition"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  const ExperimentCheck check = CheckAgainstExperiment(*o, kFull);
  EXPECT_EQ(check.error, "");
  EXPECT_DOUBLE_EQ(*check.usable.time_s, 320);
  EXPECT_FALSE(check.usable.since_ignition);
}

TEST(SinceIgnitionTest, AloneStartsAtTheIgnition) {
  auto o = Parse({"--since-ignition"});
  ASSERT_TRUE(o.ok());
  EXPECT_DOUBLE_EQ(*CheckAgainstExperiment(*o, kFull).usable.time_s, 20);
}

TEST(SinceIgnitionTest, SaysBothTimesWhenOutsideTheRecord) {
  auto o = Parse({"--time", "990", "--since-ignition"});
  ASSERT_TRUE(o.ok());
  const ExperimentCheck check = CheckAgainstExperiment(*o, kFull);
  EXPECT_EQ(check.error,
            "--time 990 --since-ignition (t = 1010 s, ignition at 20 s): outside full's record, 0 to 1000 s");
  EXPECT_FALSE(check.usable.time_s);
}

TEST(SinceIgnitionTest, StatusLineSaysTheTimeSinceIgnition) {
  EXPECT_EQ(IgnitionLine(kFull, 600), "580.0 s since ignition (at 20.0 s)");
  EXPECT_EQ(IgnitionLine(kFull, 10), "-10.0 s since ignition (at 20.0 s)");
}

}  // namespace
}  // namespace ts::viewer
