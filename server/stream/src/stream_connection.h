// The handler of one connection (see stream_server.h): its scenes with their schedulers and push
// state, and its memberships of shared sessions. Internal to ts_stream. One class in four files:
// stream_connection.cpp (requests in, replies out, close), scene_requests.cpp (open, update,
// close, playback), session_membership.cpp (shared sessions), keyframe_push.cpp (choosing,
// computing and pushing keyframes).
//
// Locking: one mutex per connection guards its scenes and memberships. It is never held while
// calling the session hub (whose listeners lock connections); the frame cache, the ticker and the
// push channel only post, so they may be called under it.
//
// Streaming: a keyframe's bytes are the cache's shared records behind a small per-send head, never
// copied per connection (only the head is built per send, cheaply, under the lock); the next one of a scene is queued
// as soon as the previous one starts going to the socket, so the socket stays busy while a scene still has at most one
// unsent push.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stream_shared.h"
#include "ts/mutex.h"
#include "ts/net/connection.h"
#include "ts/stream/frame_cache.h"
#include "ts/stream/playback_clock.h"
#include "ts/stream/scene_spec.h"
#include "ts/stream/scheduler.h"
#include "ts/stream/session_hub.h"

namespace ts::stream {

class StreamConnection final : public net::ConnectionHandler,
                               public SessionHub::Listener,
                               public std::enable_shared_from_this<StreamConnection> {
 public:
  StreamConnection(std::shared_ptr<StreamServer::Shared> shared, net::ConnectionContext context,
                   std::shared_ptr<net::PushChannel> channel);
  ~StreamConnection() override;

  void Handle(v1::Envelope request, net::ReplyCallback done) override;
  void Closed() override;
  void Abandoned() override;
  void OnSessionState(const SessionSnapshot& state) override;
  // A live experiment grew or closed: its scenes here move to the new copy (StreamServer::LivePublished).
  void OnLive(const LiveUpdate& update);

 private:
  struct Scene {
    std::uint32_t id = 0;
    std::string session;  // the shared session whose clock it follows unless detached; "" for none
    PlaybackClock own{0, 0, 0, 0};
    ScenePlan plan;
    std::uint64_t spec_version = 1;
    service::FieldModelCache::Entry model;  // plan.method on the experiment copy the scene opened on
    std::vector<double> times;              // its keyframe times
    bool live = false;                      // its experiment is live: the times grow (SceneExtended)
    std::uint64_t live_sequence = 0;        // the newest LiveUpdate applied
    double lookahead_s = 2;
    KeyframeSet sent;  // keyframes of spec_version the client holds (as far as we know); sized to times
    struct Pending {
      std::uint64_t issue = 0;
      std::uint32_t index = 0;
      bool prompt = false;  // one of the pair at the playback time: on the prompt lane (net::PushLane)
    };
    std::optional<Pending> pending;  // the keyframe being computed or queued (still replaceable)
    // Keyframes handed to the socket and not yet reported written: no longer replaceable. Usually
    // one, but two for a moment: a write's successor may start (on the other lane's thread) before
    // the finished one's completion has run.
    struct Written {
      std::uint64_t issue = 0;
      std::uint32_t index = 0;
    };
    std::vector<Written> writing;
    bool Writing(std::uint32_t index) const {
      return std::any_of(writing.begin(), writing.end(), [&](const Written& w) { return w.index == index; });
    }
    std::optional<std::chrono::steady_clock::time_point> tick_at;
  };
  struct Membership {
    std::uint64_t member_id = 0;
    Follow follow = Follow::kClockAndCamera;
    SessionSnapshot state;  // the newest this connection has seen
  };
  // Work to do once a reply has been handed back (so that it goes out before what follows it).
  using After = std::function<void()>;

  v1::Envelope Serve(const v1::Envelope& request, After& after);
  v1::Envelope Forward(const v1::Envelope& request);
  v1::Envelope OpenScene(const v1::OpenSceneRequest& request, After& after);
  v1::Envelope UpdateScene(const v1::UpdateSceneRequest& request, After& after);
  v1::Envelope CloseScene(const v1::CloseSceneRequest& request);
  v1::Envelope Playback(const v1::PlaybackRequest& request, After& after);
  v1::Envelope JoinSession(const v1::JoinSessionRequest& request);
  v1::Envelope LeaveSession(const v1::LeaveSessionRequest& request);
  v1::Envelope SetCamera(const v1::SetCameraRequest& request);
  v1::Envelope HandOver(const v1::HandOverRequest& request);
  v1::Envelope SetFollow(const v1::SetFollowRequest& request);

  // The member id of this connection in `session`, or the error reply.
  Result<std::uint64_t> MemberOf(const std::string& session);
  After EvaluateLater(std::uint32_t scene_id);

  // With mu_ held, the rest.
  bool Following(const Scene& scene) const REQUIRES(mu_);
  PlaybackState ClockOf(const Scene& scene) const REQUIRES(mu_);
  void Evaluate(Scene& scene) REQUIRES(mu_);
  void Issue(Scene& scene, std::uint32_t index, bool prompt) REQUIRES(mu_);
  void PushKeyframe(Scene& scene, Scene::Pending pending, const FrameCache::Records& records) REQUIRES(mu_);
  void ScheduleTick(Scene& scene, double delay_s) REQUIRES(mu_);
  void PushState(const SessionSnapshot& state) REQUIRES(mu_);

  void OnFrame(std::uint32_t scene_id, std::uint64_t issue, Result<FrameCache::Records> records);
  void OnStarted(std::uint32_t scene_id, std::uint64_t issue, std::uint32_t index);
  void OnPushed(std::uint32_t scene_id, std::uint64_t issue, std::uint32_t index, double time_s,
                std::uint64_t spec_version, net::PushOutcome outcome);
  void PushExtended(const Scene& scene, std::uint32_t first_index, const LiveUpdate& update) REQUIRES(mu_);
  void OnTick(std::uint32_t scene_id);

  const std::shared_ptr<StreamServer::Shared> shared_;
  const net::ConnectionContext context_;
  const std::shared_ptr<net::PushChannel> channel_;
  const std::shared_ptr<work::Lane> lane_;  // this connection's requests, in order

  ts::Mutex mu_;
  bool closed_ GUARDED_BY(mu_) = false;
  std::uint32_t next_scene_id_ GUARDED_BY(mu_) = 1;
  std::uint64_t next_issue_ GUARDED_BY(mu_) = 1;
  std::map<std::uint32_t, Scene> scenes_ GUARDED_BY(mu_);
  std::map<std::string, Membership> memberships_ GUARDED_BY(mu_);
  std::set<std::string> joining_ GUARDED_BY(mu_);
  std::map<std::string, SessionSnapshot> early_states_ GUARDED_BY(mu_);  // heard while joining
};

}  // namespace ts::stream
