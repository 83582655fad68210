#include "playback.h"

#include <vector>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

const std::vector<double> kTimes = {0, 2, 18.5, 48};

TEST(PlaybackTest, BracketFindsTheTwoKeyframesAroundTheTime) {
  auto pair = Bracket(kTimes, 10.25);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->before, 1u);
  EXPECT_EQ(pair->after, 2u);
  EXPECT_FLOAT_EQ(pair->mix, 0.5f);
}

TEST(PlaybackTest, BracketOnAKeyframeStartsThere) {
  EXPECT_EQ(Bracket(kTimes, 18.5), (KeyframePair{2, 3, 0.0f}));
}

TEST(PlaybackTest, BracketHoldsTheEndsOutsideTheRecord) {
  EXPECT_EQ(Bracket(kTimes, -5), (KeyframePair{0, 0, 0.0f}));
  EXPECT_EQ(Bracket(kTimes, 48), (KeyframePair{3, 3, 0.0f}));
  EXPECT_EQ(Bracket(kTimes, 1e9), (KeyframePair{3, 3, 0.0f}));
}

TEST(PlaybackTest, BracketWithoutKeyframesIsEmpty) { EXPECT_FALSE(Bracket({}, 1.0).has_value()); }

TEST(PlaybackTest, MixBetweenIsClamped) {
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 15), 0.5f);
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 25), 1.0f);
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 5), 0.0f);
  EXPECT_FLOAT_EQ(MixBetween(10, 10, 10), 0.0f);
}

TEST(PlaybackTest, ClockRunsInRealTimeFromTheStart) {
  PlaybackClock clock(100, 200);
  EXPECT_EQ(clock.time_s(), 100);
  EXPECT_TRUE(clock.playing());
  clock.Advance(1.5);
  EXPECT_DOUBLE_EQ(clock.time_s(), 101.5);
}

TEST(PlaybackTest, PausedClockStands) {
  PlaybackClock clock(0, 10);
  clock.TogglePlaying();
  clock.Advance(3);
  EXPECT_EQ(clock.time_s(), 0);
}

TEST(PlaybackTest, ClockStopsAtTheEndAndPlayingAgainStartsOver) {
  PlaybackClock clock(0, 10);
  clock.Advance(25);
  EXPECT_EQ(clock.time_s(), 10);
  EXPECT_FALSE(clock.playing());
  clock.TogglePlaying();
  EXPECT_EQ(clock.time_s(), 0);
  EXPECT_TRUE(clock.playing());
}

TEST(PlaybackTest, SpeedScalesTimeAndSeekStaysInTheRecord) {
  PlaybackClock clock(0, 100);
  clock.set_speed(4);
  clock.Advance(2);
  EXPECT_DOUBLE_EQ(clock.time_s(), 8);
  clock.Seek(-3);
  EXPECT_EQ(clock.time_s(), 0);
  clock.set_speed(1e6);
  EXPECT_EQ(clock.speed(), 64);
}

}  // namespace
}  // namespace ts::viewer
