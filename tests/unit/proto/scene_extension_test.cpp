// SpliceKeyframeTimes (ts/client/scene_client.h): a live scene's keyframe times after a
// SceneExtended push, an append or a late row's inserted time, and the pushes it must refuse.
#include <gtest/gtest.h>

#include <vector>

#include "ts/client/scene_client.h"

namespace ts::client {
namespace {

TEST(SpliceKeyframeTimesTest, AnExtensionAtTheEndAppends) {
  std::vector<double> times{0, 1, 2};
  const std::vector<double> tail{3, 4};
  ASSERT_TRUE(SpliceKeyframeTimes(times, 3, tail).ok());
  EXPECT_EQ(times, (std::vector<double>{0, 1, 2, 3, 4}));
}

TEST(SpliceKeyframeTimesTest, ALateRowInsertsATimeAndReplacesTheRest) {
  std::vector<double> times{0, 1, 2, 3};
  const std::vector<double> tail{1.5, 2, 3, 4};
  ASSERT_TRUE(SpliceKeyframeTimes(times, 2, tail).ok());
  EXPECT_EQ(times, (std::vector<double>{0, 1, 1.5, 2, 3, 4}));
}

TEST(SpliceKeyframeTimesTest, TheFirstExtensionOfAnEmptySceneGivesItsTimes) {
  std::vector<double> times;
  const std::vector<double> tail{10, 11};
  ASSERT_TRUE(SpliceKeyframeTimes(times, 0, tail).ok());
  EXPECT_EQ(times, tail);
}

TEST(SpliceKeyframeTimesTest, AGapMeansAMissedExtension) {
  std::vector<double> times{0, 1};
  const std::vector<double> tail{5};
  Status s = SpliceKeyframeTimes(times, 3, tail);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("missed"), std::string::npos);
  EXPECT_EQ(times, (std::vector<double>{0, 1}));
}

TEST(SpliceKeyframeTimesTest, TimesThatDoNotIncreaseAreRefused) {
  std::vector<double> times{0, 1, 2};
  const std::vector<double> before_kept{0.5};
  const std::vector<double> unsorted{3, 2.5};
  EXPECT_FALSE(SpliceKeyframeTimes(times, 2, before_kept).ok());
  EXPECT_FALSE(SpliceKeyframeTimes(times, 3, unsorted).ok());
  EXPECT_EQ(times, (std::vector<double>{0, 1, 2}));
}

TEST(PlaybackCommandTest, GoLiveIsItsOwnAction) {
  EXPECT_EQ(PlaybackCommand::GoLive().kind, PlaybackCommand::Kind::kGoLive);
}

}  // namespace
}  // namespace ts::client
