#include "ts/stream/scheduler.h"

#include <gtest/gtest.h>

#include <vector>

#include "ts/proto/playback_time.h"

namespace ts::stream {
namespace {

using Indexes = std::vector<std::uint32_t>;

// Keyframes every 10 s from 0 to 100; the server clock at 0.
class SchedulerTest : public ::testing::Test {
 protected:
  PlaybackState At(double t, bool playing = false, double speed = 1, bool loop = false) {
    PlaybackState s;
    s.playing = playing;
    s.speed = speed;
    s.loop = loop;
    s.time_s = t;
    s.start_s = 0;
    s.end_s = 100;
    return s;
  }
  Indexes Wanted(const PlaybackState& s, double lookahead_s = 2) { return WantedKeyframes(times_, s, 0, lookahead_s); }
  std::vector<double> times_{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
};

TEST_F(SchedulerTest, PausedWantsThePairFirstThenItsNeighbours) { EXPECT_EQ(Wanted(At(35)), (Indexes{3, 4, 5, 2})); }

TEST_F(SchedulerTest, OnAKeyframeThePairIsItAndTheNext) {
  EXPECT_EQ(Wanted(At(30)).at(0), 3u);
  EXPECT_EQ(Wanted(At(30)).at(1), 4u);
}

TEST_F(SchedulerTest, ThePairSentFirstIsTheBracketAViewerBlends) {
  for (double t : {0.0, 0.5, 10.0, 35.0, 99.9}) {
    const auto around = proto::BracketKeyframes(times_, t);
    ASSERT_TRUE(around.has_value());
    const Indexes wanted = Wanted(At(t));
    ASSERT_GE(wanted.size(), 2u) << t;
    EXPECT_EQ(wanted[0], around->before) << t;
    EXPECT_EQ(wanted[1], around->after) << t;
  }
}

TEST_F(SchedulerTest, PlayingWantsWhatTheLookaheadReachesInOrder) {
  // At 4x, 5 s of lookahead cover 20 s: 35 -> 55, so up to the keyframe at 60.
  EXPECT_EQ(Wanted(At(35, true, 4), 5), (Indexes{3, 4, 5, 6}));
}

TEST_F(SchedulerTest, BackwardsWantsTheLaterOneFirstAndGoesDown) {
  EXPECT_EQ(Wanted(At(35, true, -4), 5), (Indexes{4, 3, 2, 1}));
}

TEST_F(SchedulerTest, LoopingWrapsAroundTheEnd) {
  // 95 + 16 * 1 s = 111: wraps to 11, so 100, then 0, 10 and 20.
  EXPECT_EQ(Wanted(At(95, true, 16, true), 1), (Indexes{9, 10, 0, 1, 2}));
}

TEST_F(SchedulerTest, WithoutLoopTheWindowStopsAtTheEnd) { EXPECT_EQ(Wanted(At(95, true, 16), 1), (Indexes{9, 10})); }

TEST_F(SchedulerTest, BeforeTheFirstAndAfterTheLastOneKeyframeBrackets) {
  std::vector<double> later{20, 40};
  PlaybackState s = At(5);
  EXPECT_EQ(WantedKeyframes(later, s, 0, 2).front(), 0u);
  s.time_s = 60;
  EXPECT_EQ(WantedKeyframes(later, s, 0, 2).front(), 1u);
}

TEST_F(SchedulerTest, AfterASeekTheNewPairComesFirst) {
  const Indexes before = Wanted(At(12, true, 2));
  const Indexes after = Wanted(At(71, true, 2));
  EXPECT_EQ(before.front(), 1u);
  EXPECT_EQ((Indexes{after[0], after[1]}), (Indexes{7, 8}));
}

TEST_F(SchedulerTest, NoKeyframesWantsNothing) { EXPECT_TRUE(WantedKeyframes({}, At(3), 0, 2).empty()); }

TEST_F(SchedulerTest, NextChangeIsWhenTheWindowReachesTheNextKeyframe) {
  // Playing at 2x from 35 with 2 s of lookahead: the window's end (39) reaches 40 after 0.5 s.
  auto wait = NextChangeIn(times_, At(35, true, 2), 0, 2);
  ASSERT_TRUE(wait.has_value());
  EXPECT_NEAR(*wait, 0.5, 0.01);
  EXPECT_FALSE(NextChangeIn(times_, At(35), 0, 2).has_value());
}

// A set for indexes below `n` holding `members`.
KeyframeSet Holding(std::size_t n, const Indexes& members) {
  KeyframeSet held;
  held.Reset(n);
  for (std::uint32_t i : members) held.Insert(i);
  return held;
}

TEST(KeyframeSetTest, HoldsWhatWasInsertedOnceEach) {
  const KeyframeSet held = Holding(10, {3, 3, 9});
  EXPECT_TRUE(held.Contains(3) && held.Contains(9));
  EXPECT_FALSE(held.Contains(4));
  EXPECT_EQ(held.size(), 2u);
}

TEST(KeyframeSetTest, IndexesPastItsSizeAreNeverHeld) {
  const KeyframeSet held = Holding(4, {4});
  EXPECT_FALSE(held.Contains(4) || held.Contains(1000));
  EXPECT_EQ(held.size(), 0u);
}

TEST(KeyframeSetTest, RegrowKeepsWhatIsHeldBelowTheSpliceAndTakesNewIndexes) {
  KeyframeSet set;
  set.Reset(4);
  for (std::uint32_t i : {0u, 2u, 3u}) set.Insert(i);
  set.Regrow(6, 3);  // times from index 3 on replaced
  EXPECT_TRUE(set.Contains(0));
  EXPECT_TRUE(set.Contains(2));
  EXPECT_FALSE(set.Contains(3));
  set.Insert(5);
  EXPECT_TRUE(set.Contains(5));
  EXPECT_EQ(set.size(), 3u);
}

TEST(KeyframeSetTest, RetainOnlyDropsWhatFellOutOfTheWindowAndKeepsTheRest) {
  KeyframeSet held = Holding(20, {1, 5, 6, 12});
  const Indexes window{6, 7, 12, 30};  // 7 is not held, 30 is out of range
  held.RetainOnly(window);
  EXPECT_FALSE(held.Contains(1));
  EXPECT_FALSE(held.Contains(5));
  EXPECT_TRUE(held.Contains(6));
  EXPECT_TRUE(held.Contains(12));
  EXPECT_FALSE(held.Contains(7));
  EXPECT_EQ(held.size(), 2u);
  held.Insert(5);  // a dropped one may come back
  EXPECT_TRUE(held.Contains(5));
  held.RetainOnly(Indexes{5});
  EXPECT_EQ(held.size(), 1u);
  EXPECT_FALSE(held.Contains(6));
}

TEST(KeyframeSetTest, ClearEmptiesItForTheSameSize) {
  KeyframeSet held = Holding(8, {2});
  held.Clear();
  EXPECT_FALSE(held.Contains(2));
  held.Insert(7);
  EXPECT_TRUE(held.Contains(7));
  EXPECT_EQ(held.size(), 1u);
}

}  // namespace
}  // namespace ts::stream
