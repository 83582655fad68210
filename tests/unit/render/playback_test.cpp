#include "playback.h"

#include <vector>

#include <gtest/gtest.h>

namespace ts::viewer {
namespace {

const std::vector<double> kTimes = {0, 2, 18.5, 48};

TEST(PlaybackTest, BracketFindsTheTwoKeyframesAroundTheTime) {
  auto pair = BracketKeyframes(kTimes, 10.25);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->before, 1u);
  EXPECT_EQ(pair->after, 2u);
  EXPECT_FLOAT_EQ(pair->mix, 0.5f);
}

TEST(PlaybackTest, BracketOnAKeyframeStartsThere) {
  EXPECT_EQ(BracketKeyframes(kTimes, 18.5), (KeyframePair{2, 3, 0.0f}));
}

TEST(PlaybackTest, BracketHoldsTheEndsOutsideTheRecord) {
  EXPECT_EQ(BracketKeyframes(kTimes, -5), (KeyframePair{0, 0, 0.0f}));
  EXPECT_EQ(BracketKeyframes(kTimes, 48), (KeyframePair{3, 3, 0.0f}));
  EXPECT_EQ(BracketKeyframes(kTimes, 1e9), (KeyframePair{3, 3, 0.0f}));
}

TEST(PlaybackTest, BracketWithoutKeyframesIsEmpty) { EXPECT_FALSE(BracketKeyframes({}, 1.0).has_value()); }

TEST(PlaybackTest, MixBetweenIsClamped) {
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 15), 0.5f);
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 25), 1.0f);
  EXPECT_FLOAT_EQ(MixBetween(10, 20, 5), 0.0f);
  EXPECT_FLOAT_EQ(MixBetween(10, 10, 10), 0.0f);
}

TEST(PlaybackTest, StepSpeedDoublesAndHalvesWithinTheServersRange) {
  EXPECT_DOUBLE_EQ(StepSpeed(1, 1), 2);
  EXPECT_DOUBLE_EQ(StepSpeed(1, -2), 0.25);
  EXPECT_DOUBLE_EQ(StepSpeed(8, 3), 16);
  EXPECT_DOUBLE_EQ(StepSpeed(0.2, -5), 0.1);
  EXPECT_DOUBLE_EQ(StepSpeed(-2, 1), -4);  // rewinding faster stays a rewind
}

}  // namespace
}  // namespace ts::viewer
