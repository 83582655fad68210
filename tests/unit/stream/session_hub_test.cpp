#include "ts/stream/session_hub.h"

#include <gtest/gtest.h>

#include <vector>

namespace ts::stream {
namespace {

// Records every state it is told of.
class Recorder : public SessionHub::Listener {
 public:
  void OnSessionState(const SessionSnapshot& state) override { seen.push_back(state); }
  std::vector<SessionSnapshot> seen;
};

class SessionHubTest : public ::testing::Test {
 protected:
  std::shared_ptr<Recorder> NewMember() { return recorders_.emplace_back(std::make_shared<Recorder>()); }
  SessionHub::Joined Join(const std::shared_ptr<Recorder>& who, bool lead = false,
                          const std::string& experiment = "x") {
    auto joined = hub_.Join("wall", experiment, record_, lead, Follow::kClockAndCamera, who);
    EXPECT_TRUE(joined.ok());
    return joined.value();
  }
  template <typename T>
  static std::string FieldOfError(const Result<T>& r) {
    return r.status().field();
  }

  double now_ = 500;
  SessionHub hub_{[this] { return now_; }};
  SessionRecord record_{0, 2500, {0, 100, 200}};
  std::vector<std::shared_ptr<Recorder>> recorders_;
};

TEST_F(SessionHubTest, TheCreatorLeadsAndTheClockStartsPausedAtTheStart) {
  const auto joined = Join(NewMember());
  EXPECT_TRUE(joined.leading);
  EXPECT_EQ(joined.state.lead_member_id, joined.member_id);
  EXPECT_FALSE(joined.state.playback.playing);
  EXPECT_DOUBLE_EQ(joined.state.playback.time_s, 0);
  EXPECT_EQ(hub_.size(), 1u);
}

TEST_F(SessionHubTest, CreatingNeedsAnExperimentAndJoiningMustMatchIt) {
  auto none = hub_.Join("wall", "", record_, false, Follow::kClock, NewMember());
  EXPECT_EQ(FieldOfError(none), "experiment");
  Join(NewMember());
  auto other = hub_.Join("wall", "y", record_, false, Follow::kClock, NewMember());
  EXPECT_EQ(FieldOfError(other), "experiment");
  auto any = hub_.Join("wall", "", record_, false, Follow::kClock, NewMember());
  EXPECT_EQ(FieldOfError(any), "");
}

TEST_F(SessionHubTest, BadNamesAreRefused) {
  EXPECT_EQ(FieldOfError(hub_.Join("", "x", record_, false, Follow::kClock, NewMember())), "session");
  EXPECT_EQ(FieldOfError(hub_.Join("a b", "x", record_, false, Follow::kClock, NewMember())), "session");
  EXPECT_EQ(FieldOfError(hub_.Join(std::string(65, 'a'), "x", record_, false, Follow::kClock, NewMember())), "session");
}

TEST_F(SessionHubTest, ALateJoinerGetsTheCurrentStateAtOnce) {
  const auto lead = Join(NewMember(), true);
  (void)hub_.Playback("wall", lead.member_id, {PlaybackAction::Kind::kSeek, 1234});
  (void)hub_.Playback("wall", lead.member_id, {PlaybackAction::Kind::kPlay, 1});
  (void)hub_.SetCamera("wall", lead.member_id, CameraPose{{1, 0, 2}, {10, 0, 2}, {0, 0, 1}, 60});
  now_ += 10;
  const auto late = Join(NewMember());
  EXPECT_FALSE(late.leading);
  EXPECT_TRUE(late.state.playback.playing);
  EXPECT_DOUBLE_EQ(late.state.playback.TimeAt(now_), 1244);
  ASSERT_TRUE(late.state.camera.has_value());
  EXPECT_DOUBLE_EQ(late.state.camera->look_at_m[0], 10);
  EXPECT_EQ(late.state.members, 2u);
}

TEST_F(SessionHubTest, EveryChangeReachesEveryMember) {
  auto a = NewMember();
  auto b = NewMember();
  const auto lead = Join(a, true);
  Join(b);
  const std::size_t a_before = a->seen.size();
  (void)hub_.Playback("wall", lead.member_id, {PlaybackAction::Kind::kSeek, 100});
  ASSERT_FALSE(b->seen.empty());
  EXPECT_DOUBLE_EQ(b->seen.back().playback.time_s, 100);
  EXPECT_EQ(a->seen.size(), a_before + 1);
  EXPECT_GT(b->seen.back().sequence, b->seen.front().sequence);
}

TEST_F(SessionHubTest, OnlyTheLeadControlsTheClockAndTheCamera) {
  Join(NewMember(), true);
  const auto follower = Join(NewMember());
  auto played = hub_.Playback("wall", follower.member_id, {PlaybackAction::Kind::kPlay, 1});
  ASSERT_TRUE(!played.ok());
  EXPECT_EQ(played.status().code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(FieldOfError(hub_.SetCamera("wall", follower.member_id, CameraPose{})), "session");
}

TEST_F(SessionHubTest, TheLeadHandsOverToAMember) {
  const auto lead = Join(NewMember(), true);
  const auto next = Join(NewMember());
  EXPECT_EQ(FieldOfError(hub_.HandOver("wall", lead.member_id, 999)), "to_member_id");
  auto state = hub_.HandOver("wall", lead.member_id, next.member_id);
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(state.value().lead_member_id, next.member_id);
  EXPECT_EQ(FieldOfError(hub_.Playback("wall", lead.member_id, {PlaybackAction::Kind::kPlay, 1})), "session");
}

TEST_F(SessionHubTest, WhenTheLeadLeavesTheLongestJoinedMemberLeads) {
  const auto lead = Join(NewMember(), true);
  const auto second = Join(NewMember());
  Join(NewMember());
  (void)hub_.Leave("wall", lead.member_id);
  EXPECT_EQ(hub_.State("wall")->lead_member_id, second.member_id);
  EXPECT_EQ(hub_.State("wall")->members, 2u);
}

TEST_F(SessionHubTest, TheLastToLeaveEndsTheSession) {
  const auto only = Join(NewMember(), true);
  (void)hub_.Leave("wall", only.member_id);
  EXPECT_EQ(hub_.size(), 0u);
  EXPECT_FALSE(hub_.State("wall").has_value());
  EXPECT_EQ(FieldOfError(hub_.Leave("wall", only.member_id)), "session");
}

TEST_F(SessionHubTest, AskingToLeadIsGrantedOnlyWhenNobodyLeads) {
  const auto lead = Join(NewMember(), true);
  EXPECT_FALSE(Join(NewMember(), true).leading);
  (void)lead;
}

TEST_F(SessionHubTest, FollowIsKeptPerMember) {
  Join(NewMember(), true);
  const auto wall = Join(NewMember());
  auto state = hub_.SetFollow("wall", wall.member_id, Follow::kDetached);
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(hub_.FollowOf("wall", wall.member_id), Follow::kDetached);
}

TEST_F(SessionHubTest, SessionStepMovesByItsKeyframes) {
  const auto lead = Join(NewMember(), true);
  auto state = hub_.Playback("wall", lead.member_id, {PlaybackAction::Kind::kStep, 2});
  ASSERT_TRUE(state.ok());
  EXPECT_DOUBLE_EQ(state.value().time_s, 200);
}

TEST_F(SessionHubTest, ALiveRecordThatGrowsExtendsTheSessionClockAndTellsEveryMember) {
  record_.live = true;
  auto lead = NewMember();
  const auto joined = Join(lead, true);
  ASSERT_TRUE(hub_.Playback("wall", joined.member_id, {PlaybackAction::Kind::kGoLive, 1}).ok());
  const std::size_t heard = lead->seen.size();
  hub_.Extend("x", SessionRecord{0, 2600, {0, 100, 200, 2600}, true});
  ASSERT_GT(lead->seen.size(), heard);
  EXPECT_TRUE(lead->seen.back().playback.live);
  EXPECT_DOUBLE_EQ(lead->seen.back().playback.TimeAt(now_), 2600);
  hub_.Extend("other", SessionRecord{0, 9000, {}, true});
  EXPECT_DOUBLE_EQ(hub_.State("wall")->playback.end_s, 2600);
}

TEST_F(SessionHubTest, GoingLiveOnARecordThatIsNotLiveSeeksToItsEnd) {
  const auto joined = Join(NewMember(), true);
  auto state = hub_.Playback("wall", joined.member_id, {PlaybackAction::Kind::kGoLive, 1});
  ASSERT_TRUE(state.ok());
  EXPECT_FALSE(state->live);
  EXPECT_DOUBLE_EQ(state->TimeAt(now_ + 10), 2500);
}

}  // namespace
}  // namespace ts::stream
