#include "ts/work/direct_lanes.h"

#include <gtest/gtest.h>

#include <vector>

namespace ts::work {
namespace {

TEST(DirectLanesTest, PostsGoStraightToThePostFunction) {
  std::vector<Task> posted;
  auto lane = DirectLanes([&](Task t) { posted.push_back(std::move(t)); })();
  int ran = 0;
  lane->Post([&] { ++ran; });
  ASSERT_EQ(posted.size(), 1u);
  posted.front()();
  EXPECT_EQ(ran, 1);
}

TEST(DirectLanesTest, PostsAfterCancelAreDroppedWithTheirDropCallback) {
  std::vector<Task> posted;
  auto lane = DirectLanes([&](Task t) { posted.push_back(std::move(t)); })();
  lane->Cancel();
  int dropped = 0;
  lane->Post([] {}, [&] { ++dropped; });
  EXPECT_TRUE(posted.empty());
  EXPECT_EQ(dropped, 1);
}

}  // namespace
}  // namespace ts::work
