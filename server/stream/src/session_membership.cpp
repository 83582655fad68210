// StreamConnection: membership of shared sessions (join, leave, camera, hand-over, follow) and
// the session states pushed to this connection.
#include <algorithm>
#include <cmath>

#include "stream_connection.h"
#include "stream_connection_parts.h"
#include "ts/auth/access.h"
#include "ts/checkpoint.h"
#include "ts/proto/envelope.h"
#include "ts/service/metadata.h"
#include "ts/service/request_context.h"
#include "ts/stream/convert.h"
#include "ts/stream/keyframe_wire.h"
#include "ts/stream/scheduler.h"

namespace ts::stream {

using internal::Error;
using internal::SessionKey;

Result<std::uint64_t> StreamConnection::MemberOf(const std::string& session) {
  ts::MutexLock lock(mu_);
  auto it = memberships_.find(session);
  if (it == memberships_.end()) {
    return Status::NotFound("this connection is not a member of session '" + session + "'", "session");
  }
  return it->second.member_id;
}

v1::Envelope StreamConnection::JoinSession(const v1::JoinSessionRequest& request) {
  const std::string& name = request.session();
  if (!SessionHub::ValidName(name)) {
    return Error(Status::InvalidArgument("session names are 1 to 64 of A-Z a-z 0-9 _ . -, not '" + name + "'"),
                 "session");
  }
  auto follow = FollowOf(request.follow());
  if (!follow.ok()) return Error(follow.status());
  {
    ts::MutexLock lock(mu_);
    if (closed_) return Error(Status::Unavailable("the connection is closing"), "");
    if (memberships_.count(name) > 0 || joining_.count(name) > 0) {
      return Error(Status::AlreadyExists("this connection is already a member of session '" + name + "'"), "session");
    }
    if (memberships_.size() + joining_.size() >= shared_->options.max_sessions_per_connection) {
      return Error(
          Status::ResourceExhausted("a connection may join at most " +
                                    std::to_string(shared_->options.max_sessions_per_connection) + " sessions"),
          "session");
    }
    joining_.insert(name);
  }
  auto unjoin = [&] {
    ts::MutexLock lock(mu_);
    joining_.erase(name);
    early_states_.erase(name);
  };
  SessionRecord record;
  if (!request.experiment().empty()) {
    auto experiment = shared_->experiments.Get(request.experiment());
    if (!experiment.ok()) {
      unjoin();
      if (experiment.status().code() == StatusCode::kNotFound) {
        return Error(Status::NotFound("no experiment named '" + request.experiment() + "'"), "experiment");
      }
      return Error(experiment.status(), "experiment");
    }
    const core::Range span = core::RecordSpan(**experiment);
    auto live = shared_->service.IsLive(request.experiment());
    record = SessionRecord{span.min, span.max, service::KeyframeTimes(**experiment), live};
  }
  auto joined = shared_->hub.Join(name, request.experiment(), record, request.lead(), follow.value(), weak_from_this());
  if (!joined.ok()) {
    unjoin();
    return Error(joined.status());
  }
  const SessionHub::Joined& j = joined.value();
  bool left = false;
  {
    ts::MutexLock lock(mu_);
    joining_.erase(name);
    if (closed_) {
      left = true;
    } else {
      Membership m{j.member_id, follow.value(), j.state};
      auto early = early_states_.find(name);
      if (early != early_states_.end() && early->second.sequence > m.state.sequence) {
        m.state = early->second;
        PushState(m.state);  // newer than the reply's: it follows the reply
      }
      memberships_[name] = std::move(m);
    }
    early_states_.erase(name);
  }
  if (left) {
    (void)shared_->hub.Leave(name, j.member_id);
    return Error(Status::Unavailable("the connection is closing"), "");
  }
  v1::Envelope reply;
  auto* out = reply.mutable_join_session_reply();
  out->set_member_id(j.member_id);
  out->set_leading(j.leading);
  *out->mutable_state() = ToProto(j.state);
  return reply;
}

v1::Envelope StreamConnection::LeaveSession(const v1::LeaveSessionRequest& request) {
  std::uint64_t member = 0;
  {
    ts::MutexLock lock(mu_);
    auto it = memberships_.find(request.session());
    if (it == memberships_.end()) {
      return Error(Status::NotFound("this connection is not a member of session '" + request.session() + "'"),
                   "session");
    }
    member = it->second.member_id;
    const PlaybackState last = it->second.state.playback;
    memberships_.erase(it);
    // Its scenes keep the session's clock as their own, from where it was.
    for (auto& [id, scene] : scenes_) {
      if (scene.session != request.session()) continue;
      scene.session.clear();
      scene.own = PlaybackClock(last);
      Evaluate(scene);
    }
  }
  (void)shared_->hub.Leave(request.session(), member);
  v1::Envelope reply;
  reply.mutable_leave_session_reply();
  return reply;
}

v1::Envelope StreamConnection::SetCamera(const v1::SetCameraRequest& request) {
  auto camera = CameraOf(request.camera());
  if (!camera.ok()) return Error(camera.status());
  auto member = MemberOf(request.session());
  if (!member.ok()) return Error(member.status());
  auto version = shared_->hub.SetCamera(request.session(), member.value(), camera.value());
  if (!version.ok()) return Error(version.status());
  v1::Envelope reply;
  reply.mutable_set_camera_reply()->set_camera_version(version.value());
  return reply;
}

v1::Envelope StreamConnection::HandOver(const v1::HandOverRequest& request) {
  auto member = MemberOf(request.session());
  if (!member.ok()) return Error(member.status());
  auto state = shared_->hub.HandOver(request.session(), member.value(), request.to_member_id());
  if (!state.ok()) return Error(state.status());
  v1::Envelope reply;
  *reply.mutable_hand_over_reply()->mutable_state() = ToProto(state.value());
  return reply;
}

v1::Envelope StreamConnection::SetFollow(const v1::SetFollowRequest& request) {
  auto follow = FollowOf(request.follow());
  if (!follow.ok()) return Error(follow.status());
  auto member = MemberOf(request.session());
  if (!member.ok()) return Error(member.status());
  auto state = shared_->hub.SetFollow(request.session(), member.value(), follow.value());
  if (!state.ok()) return Error(state.status());
  {
    ts::MutexLock lock(mu_);
    auto it = memberships_.find(request.session());
    if (it != memberships_.end()) {
      const bool was_detached = it->second.follow == Follow::kDetached;
      it->second.follow = follow.value();
      const bool detached = it->second.follow == Follow::kDetached;
      for (auto& [id, scene] : scenes_) {
        if (scene.session != request.session() || was_detached == detached) continue;
        // Detaching: the scene's own clock goes on from the session's; attaching: it follows again.
        if (detached) scene.own = PlaybackClock(it->second.state.playback);
        Evaluate(scene);
      }
    }
  }
  v1::Envelope reply;
  *reply.mutable_set_follow_reply()->mutable_state() = ToProto(state.value());
  return reply;
}

void StreamConnection::OnSessionState(const SessionSnapshot& state) {
  ts::MutexLock lock(mu_);
  if (closed_) return;
  auto it = memberships_.find(state.name);
  if (it == memberships_.end()) {
    if (joining_.count(state.name) == 0) return;  // a notice that arrived after leaving
    auto& early = early_states_[state.name];
    if (state.sequence > early.sequence) early = state;
    return;
  }
  if (state.sequence <= it->second.state.sequence) return;  // an older one overtaken by a newer
  it->second.state = state;
  PushState(state);
  for (auto& [id, scene] : scenes_) {
    if (scene.session == state.name && Following(scene)) Evaluate(scene);
  }
}

void StreamConnection::PushState(const SessionSnapshot& state) {
  v1::Envelope push;
  *push.mutable_session_state() = ToProto(state);
  channel_->Push(SessionKey(state.name), push, nullptr);
}

}  // namespace ts::stream
