#include "stream_connection.h"

#include <algorithm>
#include <cmath>

#include "stream_connection_parts.h"
#include "ts/auth/access.h"
#include "ts/checkpoint.h"
#include "ts/proto/envelope.h"
#include "ts/service/convert_queries.h"
#include "ts/service/metadata.h"
#include "ts/service/request_context.h"
#include "ts/stream/convert.h"
#include "ts/stream/keyframe_wire.h"
#include "ts/stream/scheduler.h"

namespace ts::stream {

using internal::Error;

namespace {

// The requests served here that need role read. ClockSync needs none: it tells only the time.
bool IsStreamRequest(const v1::Envelope& e) {
  switch (e.body_case()) {
    case v1::Envelope::kOpenSceneRequest:
    case v1::Envelope::kUpdateSceneRequest:
    case v1::Envelope::kCloseSceneRequest:
    case v1::Envelope::kPlaybackRequest:
    case v1::Envelope::kJoinSessionRequest:
    case v1::Envelope::kLeaveSessionRequest:
    case v1::Envelope::kSetCameraRequest:
    case v1::Envelope::kHandOverRequest:
    case v1::Envelope::kSetFollowRequest:
      return true;
    default:
      return false;
  }
}

}  // namespace

StreamConnection::StreamConnection(std::shared_ptr<StreamServer::Shared> shared, net::ConnectionContext context,
                                   std::shared_ptr<net::PushChannel> channel)
    : shared_(std::move(shared)),
      context_(std::move(context)),
      channel_(std::move(channel)),
      lane_(shared_->open_request_lane()) {}

StreamConnection::~StreamConnection() { Closed(); }

void StreamConnection::Handle(v1::Envelope request, net::ReplyCallback done) {
  const std::uint64_t id = request.request_id();
  if (IsStreamRequest(request) && !auth::Allows(context_.role, auth::Role::kRead)) {
    v1::Envelope refused = Error(auth::Refusal(auth::Action::kRead, context_.role), "token");
    refused.set_request_id(id);
    done(std::move(refused));
    return;
  }
  if (request.has_clock_sync_request()) {
    // Answered where it arrives: a detour through the workers would only blur the timestamps.
    const double received = shared_->now();
    v1::Envelope reply;
    reply.set_request_id(id);
    auto* sync = reply.mutable_clock_sync_reply();
    sync->set_client_send_s(request.clock_sync_request().client_send_s());
    sync->set_server_receive_s(received);
    sync->set_server_send_s(shared_->now());
    done(std::move(reply));
    return;
  }
  // `done` is shared by the task and its drop: the lane calls exactly one of them.
  auto reply_to = std::make_shared<net::ReplyCallback>(std::move(done));
  auto dropped = [reply_to, id] {
    v1::Envelope cancelled = Error(Cancelled(), "");
    cancelled.set_request_id(id);
    (*reply_to)(std::move(cancelled));
  };
  lane_->Post([self = shared_from_this(), request = std::move(request), reply_to]() mutable {
    After after;
    v1::Envelope reply;
    try {
      reply = self->Serve(request, after);
    } catch (const std::exception& e) {
      reply = Error(Status::Internal(std::string("the server failed: ") + e.what()), "");
      after = nullptr;
    }
    reply.set_request_id(request.request_id());
    (*reply_to)(std::move(reply));
    if (after) after();
  }, std::move(dropped));
}

v1::Envelope StreamConnection::Serve(const v1::Envelope& request, After& after) {
  switch (request.body_case()) {
    case v1::Envelope::kOpenSceneRequest:
      return OpenScene(request.open_scene_request(), after);
    case v1::Envelope::kUpdateSceneRequest:
      return UpdateScene(request.update_scene_request(), after);
    case v1::Envelope::kCloseSceneRequest:
      return CloseScene(request.close_scene_request());
    case v1::Envelope::kPlaybackRequest:
      return Playback(request.playback_request(), after);
    case v1::Envelope::kJoinSessionRequest:
      return JoinSession(request.join_session_request());
    case v1::Envelope::kLeaveSessionRequest:
      return LeaveSession(request.leave_session_request());
    case v1::Envelope::kSetCameraRequest:
      return SetCamera(request.set_camera_request());
    case v1::Envelope::kHandOverRequest:
      return HandOver(request.hand_over_request());
    case v1::Envelope::kSetFollowRequest:
      return SetFollow(request.set_follow_request());
    case v1::Envelope::kServerStatusRequest: {
      v1::Envelope reply = Forward(request);
      if (reply.has_server_status_reply()) {
        service::SetStreamFacts(StreamFactsOf(*shared_), *reply.mutable_server_status_reply());
      }
      return reply;
    }
    default:
      return Forward(request);
  }
}

v1::Envelope StreamConnection::Forward(const v1::Envelope& request) {
  return shared_->service.Handle(request, service::RequestContext{context_.role, context_.peer, context_.token_id});
}

void StreamConnection::Abandoned() { lane_->Cancel(); }

void StreamConnection::Closed() {
  std::map<std::string, Membership> memberships;
  {
    ts::MutexLock lock(mu_);
    if (closed_) return;
    closed_ = true;
    shared_->scenes -= scenes_.size();
    scenes_.clear();
    memberships.swap(memberships_);
  }
  for (const auto& [name, m] : memberships) (void)shared_->hub.Leave(name, m.member_id);
}

}  // namespace ts::stream
