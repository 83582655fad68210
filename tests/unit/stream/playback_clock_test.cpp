#include "ts/stream/playback_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ts::stream {
namespace {

// A record from 0 to 100 s, the clock made at server time 1000.
class PlaybackClockTest : public ::testing::Test {
 protected:
  static constexpr double kT0 = 1000;
  PlaybackClock clock_{0, 100, 10, kT0};
  std::vector<double> keyframes_{0, 20, 40, 60, 80, 100};
};

TEST_F(PlaybackClockTest, StartsPausedAtItsTime) {
  EXPECT_FALSE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 50), 10);
  EXPECT_EQ(clock_.state().version, 1u);
}

TEST_F(PlaybackClockTest, PlayAdvancesAtItsSpeed) {
  clock_.Play(true, kT0);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 5), 15);
  ASSERT_TRUE((clock_.SetSpeed(4, kT0 + 5)).ok());
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 7), 23);
}

TEST_F(PlaybackClockTest, PauseHoldsTheTimeReached) {
  clock_.Play(true, kT0);
  clock_.Play(false, kT0 + 3);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 30), 13);
  EXPECT_DOUBLE_EQ(clock_.state().server_time_s, kT0 + 3);
}

TEST_F(PlaybackClockTest, NegativeSpeedRewinds) {
  ASSERT_TRUE((clock_.SetSpeed(-2, kT0)).ok());
  clock_.Play(true, kT0);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 2), 6);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 20), 0);  // clamped at the start
}

TEST_F(PlaybackClockTest, SpeedOutOfRangeIsRefusedAndChangesNothing) {
  for (double bad : {0.0, 0.05, -0.09, 16.5, -17.0}) {
    auto r = clock_.SetSpeed(bad, kT0);
    ASSERT_TRUE(!r.ok()) << bad;
    EXPECT_EQ(r.status().field(), "speed");
  }
  EXPECT_EQ(clock_.state().version, 1u);
  EXPECT_TRUE((clock_.SetSpeed(0.1, kT0)).ok());
  EXPECT_TRUE((clock_.SetSpeed(-16, kT0)).ok());
}

TEST_F(PlaybackClockTest, WithoutLoopItStopsAtTheEnd) {
  clock_.Play(true, kT0);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 500), 100);
  EXPECT_TRUE(clock_.Settle(kT0 + 500));
  EXPECT_FALSE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 100);
  EXPECT_FALSE(clock_.Settle(kT0 + 600));
}

TEST_F(PlaybackClockTest, PlayAtTheEndStartsAgain) {
  clock_.Play(true, kT0);
  clock_.Settle(kT0 + 500);
  clock_.Play(true, kT0 + 500);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 501), 1);
}

TEST_F(PlaybackClockTest, WithLoopItWrapsAround) {
  clock_.SetLoop(true, kT0);
  clock_.Play(true, kT0);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 95), 5);
  EXPECT_FALSE(clock_.Settle(kT0 + 95));
  ASSERT_TRUE((clock_.SetSpeed(-1, kT0 + 95)).ok());
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 101), 99);
}

TEST_F(PlaybackClockTest, SeekClampsAndKeepsPlaying) {
  clock_.Play(true, kT0);
  ASSERT_TRUE((clock_.Seek(30, kT0 + 2)).ok());
  EXPECT_TRUE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 3), 31);
  ASSERT_TRUE((clock_.Seek(250, kT0 + 4)).ok());
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 100);
  EXPECT_TRUE(!(clock_.Seek(std::nan(""), kT0)).ok());
}

TEST_F(PlaybackClockTest, StepFromBetweenKeyframesGoesToTheNextOrPrevious) {
  clock_.Step(1, keyframes_, kT0);  // from 10
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 20);
  clock_.Step(2, keyframes_, kT0);
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 60);
  ASSERT_TRUE((clock_.Seek(45, kT0)).ok());
  clock_.Step(-1, keyframes_, kT0);
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 40);
}

TEST_F(PlaybackClockTest, StepPausesAndClampsAtTheEnds) {
  clock_.Play(true, kT0);
  clock_.Step(50, keyframes_, kT0);
  EXPECT_FALSE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 100);
  clock_.Step(-50, keyframes_, kT0);
  EXPECT_DOUBLE_EQ(clock_.state().time_s, 0);
}

TEST_F(PlaybackClockTest, RealTimeIsSpeedOneAndPlaying) {
  ASSERT_TRUE((clock_.SetSpeed(8, kT0)).ok());
  clock_.RealTime(kT0);
  EXPECT_TRUE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.state().speed, 1);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 2.5), 12.5);
}

TEST_F(PlaybackClockTest, EveryActionGrowsTheVersion) {
  std::uint64_t v = clock_.state().version;
  clock_.Play(true, kT0);
  EXPECT_GT(clock_.state().version, v);
  v = clock_.state().version;
  clock_.SetLoop(true, kT0);
  EXPECT_GT(clock_.state().version, v);
  v = clock_.state().version;
  clock_.Step(1, keyframes_, kT0);
  EXPECT_GT(clock_.state().version, v);
}

}  // namespace
}  // namespace ts::stream

namespace ts::stream {
namespace {

// A live record: the clock rides its end and follows it as it grows; any other action leaves it.
TEST_F(PlaybackClockTest, GoingLiveRidesTheEndAsTheRecordGrows) {
  clock_.GoLive(true, kT0);
  EXPECT_TRUE(clock_.state().live);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 50), 100);
  clock_.Extend(0, 130, true, kT0 + 2);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 2), 130);
  EXPECT_TRUE(clock_.state().live);
}

TEST_F(PlaybackClockTest, ASeekLeavesTheLiveEdgeAndTheEndStillGrows) {
  clock_.GoLive(true, kT0);
  ASSERT_TRUE(clock_.Seek(40, kT0 + 1).ok());
  EXPECT_FALSE(clock_.state().live);
  clock_.Extend(0, 150, true, kT0 + 2);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 2), 40);
  EXPECT_DOUBLE_EQ(clock_.state().end_s, 150);
}

TEST_F(PlaybackClockTest, PlayWhileLiveStaysLiveAndPauseStopsAtTheEdge) {
  clock_.GoLive(true, kT0);
  const auto version = clock_.state().version;
  clock_.Play(true, kT0 + 1);
  EXPECT_TRUE(clock_.state().live);
  EXPECT_EQ(clock_.state().version, version);
  clock_.Play(false, kT0 + 2);
  EXPECT_FALSE(clock_.state().live);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 9), 100);
}

TEST_F(PlaybackClockTest, GoingLiveOnAClosedRecordSeeksToTheEndAndPauses) {
  clock_.Play(true, kT0);
  clock_.GoLive(false, kT0 + 1);
  EXPECT_FALSE(clock_.state().live);
  EXPECT_FALSE(clock_.state().playing);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 5), 100);
}

TEST_F(PlaybackClockTest, ClosingTheRecordEndsRidingItsEdgeAtItsEnd) {
  clock_.GoLive(true, kT0);
  clock_.Extend(0, 120, false, kT0 + 1);
  EXPECT_FALSE(clock_.state().live);
  EXPECT_DOUBLE_EQ(clock_.TimeAt(kT0 + 5), 120);
}

}  // namespace
}  // namespace ts::stream
