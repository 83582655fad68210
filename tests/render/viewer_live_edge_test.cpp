// The viewer's live state without a server (issue 19): held keyframes dropped where an extension
// changed their index's meaning, the clock an extension brings, the age text and the marker riding
// the edge, behind it, before the first extension and after the recording ended; --live and the
// options it is refused beside.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string_view>
#include <vector>

#include "live_edge.h"
#include "options.h"

namespace ts::viewer {
namespace {

LiveEdge Recording(double until_s, double received_server_s) {
  return {true, until_s, 1234, received_server_s, std::nullopt};
}

TEST(LiveEdgeTest, AnAppendKeepsEveryHeldKeyframe) {
  std::map<std::uint32_t, int> held{{3, 3}, {4, 4}, {5, 5}};
  DropFromIndex(held, 6);
  EXPECT_EQ(held.size(), 3u);
}

TEST(LiveEdgeTest, AnInsertedTimeDropsTheKeyframesFromItsIndexOn) {
  std::map<std::uint32_t, std::shared_ptr<int>> held;
  for (std::uint32_t i = 2; i < 8; ++i) held[i] = std::make_shared<int>(static_cast<int>(i));
  DropFromIndex(held, 5);
  ASSERT_EQ(held.size(), 3u);
  EXPECT_EQ(held.rbegin()->first, 4u);
}

TEST(LiveEdgeTest, TheExtendedClockIsThePushedOneWhenAsNew) {
  client::PlaybackState held;
  held.version = 7;
  held.end_s = 100;
  client::PlaybackState pushed = held;
  pushed.end_s = 110;
  pushed.live = true;
  EXPECT_DOUBLE_EQ(ExtendedClock(held, pushed).end_s, 110);
  EXPECT_TRUE(ExtendedClock(held, pushed).live);
}

TEST(LiveEdgeTest, AnOlderPushedClockOnlyLendsItsEnd) {
  client::PlaybackState held;
  held.version = 9;
  held.playing = true;
  held.end_s = 100;
  client::PlaybackState pushed;
  pushed.version = 8;
  pushed.end_s = 120;
  const client::PlaybackState out = ExtendedClock(held, pushed);
  EXPECT_EQ(out.version, 9u);
  EXPECT_TRUE(out.playing);
  EXPECT_DOUBLE_EQ(out.end_s, 120);
  pushed.end_s = 90;  // an end never shrinks
  EXPECT_DOUBLE_EQ(ExtendedClock(held, pushed).end_s, 100);
}

TEST(LiveEdgeTest, AgesReadAsAPersonSaysThem) {
  EXPECT_EQ(AgeText(0.84), "0.8 s");
  EXPECT_EQ(AgeText(-0.2), "0.0 s");  // the clock estimate's error
  EXPECT_EQ(AgeText(45.7), "45 s");
  EXPECT_EQ(AgeText(185), "3 min 05 s");
  EXPECT_EQ(AgeText(7380), "2 h 03 min");
}

TEST(LiveEdgeTest, RidingTheEdgeSaysHowOldTheDataIs) {
  auto marker = MarkLiveEdge(Recording(123.4, 1000.0), /*riding=*/true, 123.4, 1000.8);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->text, "LIVE · data to t = 123.4 s · 0.8 s old");
  EXPECT_EQ(marker->badge, "LIVE · t = 123.4 s · 0.8 s old");
  EXPECT_TRUE(marker->riding);
  EXPECT_FALSE(marker->stale);
}

TEST(LiveEdgeTest, BehindTheEdgeSaysHowFarAndHowToReturn) {
  auto marker = MarkLiveEdge(Recording(123.4, 1000.0), /*riding=*/false, 111.1, 1000.8);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->text,
            "live experiment · 12.3 s behind the newest data (t = 123.4 s, 0.8 s old) · End: back to the live edge");
  EXPECT_EQ(marker->badge, "12.3 s behind live · End");
  EXPECT_FALSE(marker->riding);
}

TEST(LiveEdgeTest, DataThatStoppedComingIsAWarning) {
  auto marker = MarkLiveEdge(Recording(123.4, 1000.0), true, 123.4, 1000.0 + kStaleAfterS + 5);
  ASSERT_TRUE(marker);
  EXPECT_TRUE(marker->stale);
  EXPECT_EQ(marker->text, "LIVE · data to t = 123.4 s · 15 s old");
}

TEST(LiveEdgeTest, BeforeTheFirstExtensionTheAgeIsLeftOut) {
  const LiveEdge from_metadata{true, 50, 10, std::nullopt, 995.0};
  auto marker = MarkLiveEdge(from_metadata, true, 50, 1000);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->text, "LIVE · data to t = 50.0 s");
  EXPECT_FALSE(marker->stale);
}

TEST(LiveEdgeTest, NothingComingSinceTheViewerOpenedIsAWarning) {
  const LiveEdge from_metadata{true, 50, 10, std::nullopt, 1000.0};
  auto marker = MarkLiveEdge(from_metadata, true, 50, 1042);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->text, "LIVE · data to t = 50.0 s · no new data for 42 s");
  EXPECT_TRUE(marker->stale);
}

TEST(LiveEdgeTest, AnEndedRecordingSaysSo) {
  auto marker = MarkLiveEdge(LiveEdge{false, 2507, 86, 1000.0, std::nullopt}, true, 2507, 1001);
  ASSERT_TRUE(marker);
  EXPECT_EQ(marker->text, "recording ended · data to t = 2507.0 s");
  EXPECT_EQ(marker->badge, "recording ended");
  EXPECT_TRUE(marker->ended);
  EXPECT_FALSE(marker->riding);
}

TEST(LiveEdgeTest, NoMarkerOnAnExperimentThatWasNeverLive) { EXPECT_FALSE(MarkLiveEdge(std::nullopt, false, 10, 10)); }

TEST(LiveEdgeTest, TheEdgeOfAnExtensionIsItsData) {
  client::SceneExtension e;
  e.data = {true, 321.5, 42};
  e.received_server_time_s = 77.25;
  const LiveEdge edge = EdgeOf(e);
  EXPECT_TRUE(edge.recording);
  EXPECT_DOUBLE_EQ(edge.until_s, 321.5);
  EXPECT_EQ(edge.rows, 42);
  EXPECT_EQ(edge.received_server_s, 77.25);
}

Result<ViewerOptions> Parse(std::vector<std::string_view> args) { return ParseViewerOptions(args); }

TEST(LiveOptionTest, LiveIsRead) {
  auto o = Parse({"--server", "h:1", "--live"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_TRUE(o->live);
  EXPECT_FALSE(Parse({"--server", "h:1"})->live);
  EXPECT_TRUE(Parse({"--server", "h:1", "--live", "--session", "s", "--lead"}).ok());
}

TEST(LiveOptionTest, LiveIsRefusedBesideAnotherTimeOrClock) {
  auto message = [](std::vector<std::string_view> args) { return Parse(std::move(args)).status().message(); };
  EXPECT_EQ(message({"--server", "h:1", "--live", "--time", "10"}),
            "--live and --time: choose one (--live rides the newest data)");
  EXPECT_EQ(message({"--server", "h:1", "--live", "--compare", "other"}),
            "--live: not with --compare (the split view plays recorded experiments only)");
  EXPECT_NE(message({"--server", "h:1", "--live", "--benchmark"}).find("--live: not with --tour or --benchmark"),
            std::string::npos);
  EXPECT_EQ(message({"--server", "h:1", "--live", "--session", "s"}),
            "--live with --session needs --lead (a follower's clock is its lead's)");
}

}  // namespace
}  // namespace ts::viewer
