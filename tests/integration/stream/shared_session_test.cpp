// Shared sessions against the in-process server: followers show the lead's instant within 20 ms,
// a late joiner has the state at once, the lead hands over or leaves, and scenes follow (or detach
// from) the session's clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stream_support.h"
#include "test_support.h"

namespace ts::testing {
namespace {

using namespace std::chrono_literals;
using client::Follow;
using client::PlaybackCommand;

class SharedSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    server_ = TestServer::Start(&error);
    ASSERT_NE(server_, nullptr) << error;
  }
  std::unique_ptr<client::SceneClient> Connect() {
    std::string error;
    auto c = ConnectScenes(server_->port(), &error);
    EXPECT_NE(c, nullptr) << error;
    return c;
  }
  // The next pushed state whose clock has `version` or later.
  static std::optional<client::SessionState> StateWithVersion(client::SceneClient& c, std::uint64_t version) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (std::chrono::steady_clock::now() < deadline) {
      auto s = c.NextSessionState(500ms);
      if (s && s->playback.version >= version) return s;
    }
    return std::nullopt;
  }
  std::unique_ptr<TestServer> server_;
};

TEST_F(SharedSessionTest, FollowersShowTheLeadsInstantWithinTwentyMilliseconds) {
  auto lead = Connect();
  auto joined = lead->JoinSession("wall", kSample, true);
  ASSERT_TRUE(joined.ok()) << joined.status().ToString();
  EXPECT_TRUE(joined->leading);
  std::vector<std::unique_ptr<client::SceneClient>> followers;
  for (int i = 0; i < 3; ++i) {
    followers.push_back(Connect());
    ASSERT_TRUE(
        followers.back()->JoinSession("wall", "", false, i == 0 ? Follow::kClockAndCamera : Follow::kClock).ok());
  }
  ASSERT_TRUE(lead->SessionPlayback("wall", PlaybackCommand::Seek(600)).ok());
  auto playing = lead->SessionPlayback("wall", PlaybackCommand::RealTime());
  ASSERT_TRUE(playing.ok());
  std::vector<client::PlaybackState> clocks;
  for (auto& f : followers) {
    auto s = StateWithVersion(*f, playing->version);
    ASSERT_TRUE(s.has_value());
    clocks.push_back(s->playback);
  }
  for (int round = 0; round < 20; ++round) {
    const double lead_time = lead->ExperimentTimeNow(*playing);
    for (std::size_t i = 0; i < followers.size(); ++i) {
      EXPECT_NEAR(followers[i]->ExperimentTimeNow(clocks[i]), lead_time, 0.020) << "follower " << i;
    }
    std::this_thread::sleep_for(25ms);
  }
  EXPECT_GT(lead->ExperimentTimeNow(*playing), 600.4);
}

TEST_F(SharedSessionTest, ALateJoinerGetsTheStateAtOnce) {
  auto lead = Connect();
  ASSERT_TRUE(lead->JoinSession("briefing", kSample, true).ok());
  ASSERT_TRUE(lead->SessionPlayback("briefing", PlaybackCommand::Seek(1500)).ok());
  ASSERT_TRUE(lead->SessionPlayback("briefing", PlaybackCommand::Speed(4)).ok());
  auto playing = lead->SessionPlayback("briefing", PlaybackCommand::Play());
  ASSERT_TRUE(playing.ok());
  auto version = lead->SetCamera("briefing", {{610, 0, 2}, {640, 0, 3}, {0, 0, 1}, 55});
  ASSERT_TRUE(version.ok());
  std::this_thread::sleep_for(300ms);

  auto late = Connect();
  auto joined = late->JoinSession("briefing");
  ASSERT_TRUE(joined.ok());
  EXPECT_FALSE(joined->leading);
  EXPECT_EQ(joined->state.members, 2u);
  EXPECT_EQ(joined->state.playback.version, playing->version);
  EXPECT_TRUE(joined->state.playback.playing);
  EXPECT_DOUBLE_EQ(joined->state.playback.speed, 4);
  ASSERT_TRUE(joined->state.camera.has_value());
  EXPECT_DOUBLE_EQ(joined->state.camera->look_at_m[0], 640);
  EXPECT_EQ(joined->state.camera_version, *version);
  EXPECT_NEAR(late->ExperimentTimeNow(joined->state.playback), lead->ExperimentTimeNow(*playing), 0.020 * 4);
}

TEST_F(SharedSessionTest, OnlyTheLeadControlsAndTheLeadCanHandOver) {
  auto lead = Connect();
  auto other = Connect();
  ASSERT_TRUE(lead->JoinSession("ops", kSample, true).ok());
  auto member = other->JoinSession("ops", kSample, true);  // asks to lead, but someone does
  ASSERT_TRUE(member.ok());
  EXPECT_FALSE(member->leading);
  auto refused = other->SessionPlayback("ops", PlaybackCommand::Play());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kPermissionDenied);
  auto handed = lead->HandOver("ops", member->member_id);
  ASSERT_TRUE(handed.ok());
  EXPECT_EQ(handed->lead_member_id, member->member_id);
  EXPECT_TRUE(other->SessionPlayback("ops", PlaybackCommand::Play()).ok());
  EXPECT_FALSE(lead->SessionPlayback("ops", PlaybackCommand::Pause()).ok());
}

TEST_F(SharedSessionTest, WhenTheLeadDisconnectsTheLongestJoinedMemberLeads) {
  auto lead = Connect();
  auto first = Connect();
  auto second = Connect();
  ASSERT_TRUE(lead->JoinSession("night", kSample, true).ok());
  auto a = first->JoinSession("night");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(second->JoinSession("night").ok());
  lead.reset();  // the connection closes without a LeaveSession
  std::optional<client::SessionState> told;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    auto s = second->NextSessionState(500ms);
    if (s && s->lead_member_id == a->member_id) {
      told = s;
      break;
    }
  }
  ASSERT_TRUE(told.has_value());
  EXPECT_EQ(told->members, 2u);
  EXPECT_TRUE(first->SessionPlayback("night", PlaybackCommand::Play()).ok());
}

TEST_F(SharedSessionTest, ASceneOnASessionFollowsItsClock) {
  auto lead = Connect();
  auto wall = Connect();
  ASSERT_TRUE(lead->JoinSession("tiles", kSample, true).ok());
  ASSERT_TRUE(wall->JoinSession("tiles").ok());
  auto scene = wall->OpenScene(Section({"temperature"}, 616, 8, 8), 0, "tiles");
  ASSERT_TRUE(scene.ok()) << scene.status().ToString();
  EXPECT_TRUE(WaitForKeyframe(*wall, scene->scene_id, 0, 20s).has_value());
  ASSERT_TRUE(lead->SessionPlayback("tiles", PlaybackCommand::Seek(2000)).ok());
  const auto hi = static_cast<std::uint32_t>(
      std::upper_bound(scene->keyframe_times_s.begin(), scene->keyframe_times_s.end(), 2000.0) -
      scene->keyframe_times_s.begin());
  auto k = WaitForKeyframe(*wall, scene->scene_id, hi - 1, 20s);
  ASSERT_TRUE(k.has_value());
  EXPECT_DOUBLE_EQ(k->playback.time_s, 2000);
  // Its own clock is the session's: it cannot be moved on its own.
  EXPECT_FALSE(wall->Playback(scene->scene_id, PlaybackCommand::Play()).ok());
}

TEST_F(SharedSessionTest, ADetachedMemberKeepsItsOwnClockAndCanComeBack) {
  auto lead = Connect();
  auto engineer = Connect();
  ASSERT_TRUE(lead->JoinSession("lab", kSample, true).ok());
  ASSERT_TRUE(engineer->JoinSession("lab", "", false, Follow::kClock).ok());
  auto scene = engineer->OpenScene(Section({"temperature"}, 616, 8, 8), 0, "lab");
  ASSERT_TRUE(scene.ok());
  ASSERT_TRUE(engineer->SetFollow("lab", Follow::kDetached).ok());
  auto own = engineer->Playback(scene->scene_id, PlaybackCommand::Seek(300));
  ASSERT_TRUE(own.ok()) << own.status().ToString();
  auto session = lead->SessionPlayback("lab", PlaybackCommand::Seek(2200));
  ASSERT_TRUE(session.ok());
  std::this_thread::sleep_for(200ms);
  auto again = engineer->Playback(scene->scene_id, PlaybackCommand::Pause());
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again->time_s, 300);  // the session's seek did not move it
  ASSERT_TRUE(engineer->SetFollow("lab", Follow::kClock).ok());
  EXPECT_FALSE(engineer->Playback(scene->scene_id, PlaybackCommand::Play()).ok());
}

TEST_F(SharedSessionTest, JoinAndSceneErrorsAreReplies) {
  auto c = Connect();
  EXPECT_EQ(c->JoinSession("no experiment yet").status().code(), StatusCode::kInvalidArgument);  // bad name
  EXPECT_EQ(c->JoinSession("fresh").status().code(), StatusCode::kInvalidArgument);              // creating needs one
  EXPECT_EQ(c->JoinSession("fresh", "nope").status().code(), StatusCode::kNotFound);
  ASSERT_TRUE(c->JoinSession("fresh", kSample).ok());
  EXPECT_EQ(c->JoinSession("fresh", kSample).status().code(), StatusCode::kAlreadyExists);
  EXPECT_FALSE(c->OpenScene(Section({"temperature"}, 616, 4, 4), 0, "elsewhere").ok());
  EXPECT_TRUE(c->LeaveSession("fresh").ok());
  EXPECT_EQ(c->LeaveSession("fresh").code(), StatusCode::kNotFound);
  EXPECT_TRUE(c->status().ok());
}

}  // namespace
}  // namespace ts::testing
