#include "stream_connection.h"

#include <algorithm>
#include <cmath>

#include "ts/auth/access.h"
#include "ts/checkpoint.h"
#include "ts/proto/envelope.h"
#include "ts/service/metadata.h"
#include "ts/service/request_context.h"
#include "ts/stream/convert.h"
#include "ts/stream/keyframe_wire.h"
#include "ts/stream/scheduler.h"

namespace ts::stream {
namespace {

// How many keyframes beyond the one being sent are computed ahead.
constexpr std::size_t kPrefetch = 2;
// While a keyframe of a scene is queued or being written, its completion re-evaluates the scene:
// a wake-up is then only needed for a client too slow to take it (whose queued keyframe goes
// stale), and one this often is enough for that. At 16x, finer wake-ups cost two thread switches
// every 30 ms per scene for nothing.
constexpr double kBusyRecheckS = 0.25;

v1::Envelope Error(const Status& e) { return proto::MakeErrorReply(0, e); }
v1::Envelope Error(Status status, std::string field) { return proto::MakeErrorReply(0, status, std::move(field)); }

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

std::string SceneKey(std::uint32_t id) { return "scene:" + std::to_string(id); }
std::string SessionKey(const std::string& name) { return "session:" + name; }

}  // namespace

StreamConnection::StreamConnection(std::shared_ptr<StreamServer::Core> core, net::ConnectionContext context,
                                   std::shared_ptr<net::PushChannel> channel)
    : core_(std::move(core)),
      context_(std::move(context)),
      channel_(std::move(channel)),
      lane_(core_->open_request_lane()) {}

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
    const double received = core_->now();
    v1::Envelope reply;
    reply.set_request_id(id);
    auto* sync = reply.mutable_clock_sync_reply();
    sync->set_client_send_s(request.clock_sync_request().client_send_s());
    sync->set_server_receive_s(received);
    sync->set_server_send_s(core_->now());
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
        auto* status = reply.mutable_server_status_reply();
        status->set_scenes(static_cast<std::uint32_t>(core_->scenes.load()));
        status->set_sessions(static_cast<std::uint32_t>(core_->hub.size()));
        status->set_keyframes_sent(core_->keyframes_sent.load());
        status->set_frames_computed(core_->frames.computed());
      }
      return reply;
    }
    default:
      return Forward(request);
  }
}

v1::Envelope StreamConnection::Forward(const v1::Envelope& request) {
  return core_->service.Handle(request, service::RequestContext{context_.role, context_.peer, context_.token_id});
}

// ---- Scenes

v1::Envelope StreamConnection::OpenScene(const v1::OpenSceneRequest& request, After& after) {
  const v1::SceneSpec& spec = request.spec();
  if (spec.experiment().empty())
    return Error(Status::InvalidArgument("the scene names no experiment"), "spec.experiment");
  auto experiment = core_->experiments.Get(spec.experiment());
  if (!experiment.ok()) {
    if (experiment.status().code() == StatusCode::kNotFound) {
      return Error(Status::NotFound("no experiment named '" + spec.experiment() + "'"), "spec.experiment");
    }
    return Error(experiment.status(), "spec.experiment");
  }
  auto checked = CheckSceneSpec(spec, (*experiment)->info.tunnel, core_->options.limits);
  if (!checked.ok()) return Error(checked.status());
  ScenePlan plan = std::move(checked.value());
  double lookahead = request.lookahead_s();
  if (!std::isfinite(lookahead) || lookahead < 0 || lookahead > core_->options.max_lookahead_s) {
    return Error(Status::InvalidArgument("lookahead_s must be between 0 and " +
                                         std::to_string(core_->options.max_lookahead_s) + " s"),
                 "lookahead_s");
  }
  if (lookahead == 0) lookahead = core_->options.default_lookahead_s;
  if (request.session().empty() && !std::isfinite(request.time_s())) {
    return Error(Status::InvalidArgument("time_s must be finite"), "time_s");
  }
  auto model = core_->models.Get(*experiment, plan.method);
  if (!model.ok()) return Error(model.status(), "spec.experiment");  // its [derivation] table

  const core::Range span = core::RecordSpan(**experiment);
  std::vector<double> times = service::KeyframeTimes(**experiment);

  ts::MutexLock lock(mu_);
  if (closed_) return Error(Status::Unavailable("the connection is closing"), "");
  if (scenes_.size() >= core_->options.max_scenes_per_connection) {
    return Error(Status::ResourceExhausted("a connection may hold at most " +
                                           std::to_string(core_->options.max_scenes_per_connection) +
                                           " scenes: close one first"),
                 "");
  }
  if (!request.session().empty()) {
    auto m = memberships_.find(request.session());
    if (m == memberships_.end()) {
      return Error(Status::InvalidArgument("join session '" + request.session() + "' before opening a scene on it"),
                   "session");
    }
    if (m->second.state.experiment != plan.experiment) {
      return Error(Status::InvalidArgument("session '" + request.session() + "' is on experiment '" +
                                           m->second.state.experiment + "', not '" + plan.experiment + "'"),
                   "session");
    }
  }
  Scene scene;
  scene.id = next_scene_id_++;
  scene.session = request.session();
  scene.own = PlaybackClock(span.min, span.max, request.session().empty() ? request.time_s() : span.min, core_->now());
  scene.plan = std::move(plan);
  scene.model = std::move(model).value();
  scene.times = std::move(times);
  scene.sent.Reset(scene.times.size());
  scene.lookahead_s = lookahead;
  Scene& s = scenes_.emplace(scene.id, std::move(scene)).first->second;
  ++core_->scenes;

  v1::Envelope reply;
  auto* out = reply.mutable_open_scene_reply();
  out->set_scene_id(s.id);
  out->set_spec_version(s.spec_version);
  *out->mutable_grid() = ToProto(s.plan.grid);
  for (double t : s.times) out->add_keyframe_times_s(t);
  *out->mutable_playback() = ToProto(ClockOf(s));
  after = EvaluateLater(s.id);
  return reply;
}

v1::Envelope StreamConnection::UpdateScene(const v1::UpdateSceneRequest& request, After& after) {
  service::ExperimentCache::Entry experiment;
  {
    ts::MutexLock lock(mu_);
    auto it = scenes_.find(request.scene_id());
    if (it == scenes_.end()) {
      return Error(Status::NotFound("no scene " + std::to_string(request.scene_id()) + " on this connection"),
                   "scene_id");
    }
    if (request.spec().experiment() != it->second.plan.experiment) {
      return Error(Status::InvalidArgument("a scene stays on its experiment '" + it->second.plan.experiment +
                                           "': open another scene for '" + request.spec().experiment() + "'"),
                   "spec.experiment");
    }
    experiment = it->second.model->experiment;
  }
  auto checked = CheckSceneSpec(request.spec(), experiment->info.tunnel, core_->options.limits);
  if (!checked.ok()) return Error(checked.status());
  ScenePlan plan = std::move(checked.value());
  auto model = core_->models.Get(experiment, plan.method);
  if (!model.ok()) return Error(model.status(), "spec.experiment");

  ts::MutexLock lock(mu_);
  auto it = scenes_.find(request.scene_id());
  if (it == scenes_.end()) {
    return Error(Status::NotFound("no scene " + std::to_string(request.scene_id()) + " on this connection"),
                 "scene_id");
  }
  Scene& s = it->second;
  s.plan = std::move(plan);
  // The scene keeps its experiment copy, so its keyframe times stay those the client was given.
  s.model = std::move(model).value();
  ++s.spec_version;
  s.sent.Clear();
  s.pending.reset();
  s.writing.clear();  // of the old spec: its completion no longer counts
  v1::Envelope reply;
  reply.mutable_update_scene_reply()->set_spec_version(s.spec_version);
  *reply.mutable_update_scene_reply()->mutable_grid() = ToProto(s.plan.grid);
  after = EvaluateLater(s.id);
  return reply;
}

v1::Envelope StreamConnection::CloseScene(const v1::CloseSceneRequest& request) {
  ts::MutexLock lock(mu_);
  if (scenes_.erase(request.scene_id()) == 0) {
    return Error(Status::NotFound("no scene " + std::to_string(request.scene_id()) + " on this connection"),
                 "scene_id");
  }
  --core_->scenes;
  v1::Envelope reply;
  reply.mutable_close_scene_reply();
  return reply;
}

v1::Envelope StreamConnection::Playback(const v1::PlaybackRequest& request, After& after) {
  auto action = ActionOf(request);
  if (!action.ok()) return Error(action.status());
  v1::Envelope reply;
  if (!request.session().empty()) {
    auto member = MemberOf(request.session());
    if (!member.ok()) return Error(member.status());
    // The hub tells every member, this one too, and their scenes re-plan from that notice.
    auto state = core_->hub.Playback(request.session(), member.value(), action.value());
    if (!state.ok()) return Error(state.status());
    *reply.mutable_playback_reply()->mutable_playback() = ToProto(state.value());
    return reply;
  }
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(request.scene_id());
  if (it == scenes_.end()) {
    return Error(Status::NotFound("no scene " + std::to_string(request.scene_id()) + " on this connection"),
                 "scene_id");
  }
  Scene& s = it->second;
  if (Following(s)) {
    return Error(Status::InvalidArgument("scene " + std::to_string(s.id) + " follows session '" + s.session +
                                         "': control the session (PlaybackRequest.session) or detach first"),
                 "scene_id");
  }
  auto applied = Apply(s.own, action.value(), s.times, core_->now());
  if (!applied.ok()) return Error(applied.status());
  *reply.mutable_playback_reply()->mutable_playback() = ToProto(s.own.state());
  after = EvaluateLater(s.id);
  return reply;
}

StreamConnection::After StreamConnection::EvaluateLater(std::uint32_t scene_id) {
  return [weak = weak_from_this(), scene_id] {
    if (auto self = weak.lock()) self->OnTick(scene_id);
  };
}

// ---- Shared sessions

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
    if (memberships_.size() + joining_.size() >= core_->options.max_sessions_per_connection) {
      return Error(Status::ResourceExhausted("a connection may join at most " +
                                             std::to_string(core_->options.max_sessions_per_connection) + " sessions"),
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
    auto experiment = core_->experiments.Get(request.experiment());
    if (!experiment.ok()) {
      unjoin();
      if (experiment.status().code() == StatusCode::kNotFound) {
        return Error(Status::NotFound("no experiment named '" + request.experiment() + "'"), "experiment");
      }
      return Error(experiment.status(), "experiment");
    }
    const core::Range span = core::RecordSpan(**experiment);
    record = SessionRecord{span.min, span.max, service::KeyframeTimes(**experiment)};
  }
  auto joined = core_->hub.Join(name, request.experiment(), record, request.lead(), follow.value(), weak_from_this());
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
    (void)core_->hub.Leave(name, j.member_id);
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
  (void)core_->hub.Leave(request.session(), member);
  v1::Envelope reply;
  reply.mutable_leave_session_reply();
  return reply;
}

v1::Envelope StreamConnection::SetCamera(const v1::SetCameraRequest& request) {
  auto camera = FromProto(request.camera());
  if (!camera.ok()) return Error(camera.status());
  auto member = MemberOf(request.session());
  if (!member.ok()) return Error(member.status());
  auto version = core_->hub.SetCamera(request.session(), member.value(), camera.value());
  if (!version.ok()) return Error(version.status());
  v1::Envelope reply;
  reply.mutable_set_camera_reply()->set_camera_version(version.value());
  return reply;
}

v1::Envelope StreamConnection::HandOver(const v1::HandOverRequest& request) {
  auto member = MemberOf(request.session());
  if (!member.ok()) return Error(member.status());
  auto state = core_->hub.HandOver(request.session(), member.value(), request.to_member_id());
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
  auto state = core_->hub.SetFollow(request.session(), member.value(), follow.value());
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

void StreamConnection::Abandoned() { lane_->Cancel(); }

void StreamConnection::Closed() {
  std::map<std::string, Membership> memberships;
  {
    ts::MutexLock lock(mu_);
    if (closed_) return;
    closed_ = true;
    core_->scenes -= scenes_.size();
    scenes_.clear();
    memberships.swap(memberships_);
  }
  for (const auto& [name, m] : memberships) (void)core_->hub.Leave(name, m.member_id);
}

// ---- Streaming keyframes

bool StreamConnection::Following(const Scene& scene) const {
  if (scene.session.empty()) return false;
  auto it = memberships_.find(scene.session);
  return it != memberships_.end() && it->second.follow != Follow::kDetached;
}

PlaybackState StreamConnection::ClockOf(const Scene& scene) const {
  if (Following(scene)) return memberships_.at(scene.session).state.playback;
  return scene.own.state();
}

void StreamConnection::OnTick(std::uint32_t scene_id) {
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(scene_id);
  if (closed_ || it == scenes_.end()) return;
  it->second.tick_at.reset();
  Evaluate(it->second);
}

void StreamConnection::Evaluate(Scene& scene) {
  if (closed_) return;
  const double now = core_->now();
  if (!Following(scene)) scene.own.Settle(now);
  const PlaybackState clock = ClockOf(scene);
  const std::vector<std::uint32_t> wanted = WantedKeyframes(scene.times, clock, now, scene.lookahead_s);
  // What fell out of the window the client may have dropped: it is sent again if wanted again.
  scene.sent.RetainOnly(wanted);
  std::vector<std::uint32_t> missing;
  for (std::uint32_t w : wanted) {
    if (!scene.sent.Contains(w) && !scene.Writing(w)) missing.push_back(w);
    if (missing.size() > kPrefetch) break;  // the next one and those prefetched are all that is used
  }
  // The most urgent missing keyframe goes out next; one in flight already for it is left alone,
  // one in flight for another (a seek, a moved pair) is overtaken (replaced if still unsent).
  if (!missing.empty() && (!scene.pending || scene.pending->index != missing.front())) {
    // The pair at the playback time is what the client shows now (after a seek, a step, a new
    // spec); the rest is sent ahead of need.
    const std::uint32_t next = missing.front();
    const bool prompt = next == wanted[0] || (wanted.size() > 1 && next == wanted[1]);
    Issue(scene, next, prompt);
  }
  if (missing.size() > 1) {
    FrameCache::Request ahead{scene.model,     scene.plan.fields, scene.plan.nearest_sensor,
                              scene.plan.grid, 0,                 scene.plan.encoding};
    for (std::size_t i = 1; i < missing.size() && i <= kPrefetch; ++i) {
      ahead.time_s = scene.times[missing[i]];
      core_->frames.Prefetch(ahead);
    }
  }
  if (auto wait = NextChangeIn(scene.times, clock, now, scene.lookahead_s)) {
    const bool busy = scene.pending || !scene.writing.empty();
    ScheduleTick(scene, busy ? std::max(*wait, kBusyRecheckS) : *wait);
  }
}

void StreamConnection::Issue(Scene& scene, std::uint32_t index, bool prompt) {
  const std::uint64_t issue = next_issue_++;
  scene.pending = Scene::Pending{issue, index, prompt};
  FrameCache::Request request{scene.model,     scene.plan.fields,  scene.plan.nearest_sensor,
                              scene.plan.grid, scene.times[index], scene.plan.encoding};
  // Cached and encoded already: pushed from here, without a detour through a worker (two thread
  // wake-ups fewer per keyframe).
  if (auto records = core_->frames.TryGet(request)) {
    PushKeyframe(scene, *scene.pending, *records);
    return;
  }
  core_->frames.Get(request, [weak = weak_from_this(), id = scene.id, issue](Result<FrameCache::Records> records) {
    if (auto self = weak.lock()) self->OnFrame(id, issue, std::move(records));
  });
}

void StreamConnection::PushKeyframe(Scene& scene, Scene::Pending pending, const FrameCache::Records& records) {
  const std::uint64_t issue = pending.issue;
  const std::uint32_t index = pending.index;
  v1::Keyframe head;
  head.set_scene_id(scene.id);
  head.set_spec_version(scene.spec_version);
  head.set_index(index);
  head.set_time_s(scene.times[index]);
  *head.mutable_grid() = ToProto(scene.plan.grid);
  *head.mutable_playback() = ToProto(ClockOf(scene));
  auto bytes = KeyframeFrameHead(head, records, core_->options.limits.max_message_bytes);
  if (!bytes.ok()) {
    // Cannot be sent: skipped (counted as held) rather than retried for ever.
    scene.sent.Insert(index);
    scene.pending.reset();
    Evaluate(scene);
    return;
  }
  const std::uint32_t scene_id = scene.id;
  const std::uint64_t spec_version = scene.spec_version;
  channel_->PushParts(
      SceneKey(scene_id), std::move(bytes).value(), records, pending.prompt ? net::PushLane::kPrompt : net::PushLane::kBulk,
      [weak = weak_from_this(), scene_id, issue, index] {
        if (auto self = weak.lock()) self->OnStarted(scene_id, issue, index);
      },
      [weak = weak_from_this(), scene_id, issue, index, spec_version](net::PushOutcome outcome) {
        if (auto self = weak.lock()) self->OnPushed(scene_id, issue, index, spec_version, outcome);
      });
}

void StreamConnection::ScheduleTick(Scene& scene, double delay_s) {
  const auto when = Ticker::Clock::now() + std::chrono::duration_cast<Ticker::Clock::duration>(
                                               std::chrono::duration<double>(std::max(0.0, delay_s)));
  if (scene.tick_at && *scene.tick_at <= when) return;
  scene.tick_at = when;
  // The ticker holds no strong reference and does no work itself: it books the wake-up on a worker.
  core_->ticker.At(when, [weak = weak_from_this(), id = scene.id, post = core_->post] {
    post([weak, id] {
      if (auto self = weak.lock()) self->OnTick(id);
    });
  });
}

void StreamConnection::OnFrame(std::uint32_t scene_id, std::uint64_t issue, Result<FrameCache::Records> records) {
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(scene_id);
  if (closed_ || it == scenes_.end()) return;
  Scene& s = it->second;
  if (!s.pending || s.pending->issue != issue) return;  // overtaken while it was computed
  if (!records.ok()) {
    // Cannot be encoded: skipped (counted as held) rather than retried for ever.
    s.sent.Insert(s.pending->index);
    s.pending.reset();
    Evaluate(s);
    return;
  }
  // Only the small head is built here: the records are shared, so this is cheap under the lock.
  PushKeyframe(s, *s.pending, *records);
}

void StreamConnection::OnStarted(std::uint32_t scene_id, std::uint64_t issue, std::uint32_t index) {
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(scene_id);
  if (closed_ || it == scenes_.end()) return;
  Scene& s = it->second;
  // Tracked even when a newer one has taken its place as pending meanwhile (it was booked for the
  // socket just before): it goes out all the same, and must not be issued again until it has.
  s.writing.push_back(Scene::Written{issue, index});
  if (!s.pending || s.pending->issue != issue) return;
  // No longer replaceable: the next keyframe may now wait in the queue behind it.
  s.pending.reset();
  Evaluate(s);
}

void StreamConnection::OnPushed(std::uint32_t scene_id, std::uint64_t issue, std::uint32_t index,
                                std::uint64_t spec_version, net::PushOutcome outcome) {
  if (outcome == net::PushOutcome::kWritten) ++core_->keyframes_sent;
  if (outcome == net::PushOutcome::kDropped) return;  // the connection is closing: nothing more goes out
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(scene_id);
  if (closed_ || it == scenes_.end()) return;
  Scene& s = it->second;
  if (outcome == net::PushOutcome::kWritten && s.spec_version == spec_version) s.sent.Insert(index);
  if (s.pending && s.pending->issue == issue) s.pending.reset();
  std::erase_if(s.writing, [&](const Scene::Written& w) { return w.issue == issue; });
  // One still pending is followed by its own start or completion, which evaluates then (with the
  // session's writes, at once: a write's completion starts the next one first).
  if (!s.pending) Evaluate(s);
}

}  // namespace ts::stream
