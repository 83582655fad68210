// The streaming client on an internal::WireConnection: plain structs to and from the wire, decoded
// keyframes into callbacks or bounded queues, and the clock-offset estimate kept fresh by a small
// resync thread (which also keeps an idle viewer's connection alive).
#include "ts/client/scene_client.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <thread>

#include "client_convert.h"
#include "ts/mutex.h"
#include "ts/proto/playback_time.h"
#include "wire_connection.h"

namespace ts::client {
namespace {

namespace v1 = ::tunnelsight::v1;
using internal::Clock;
using internal::Guarded;

double Seconds(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

SceneExtension FromProto(const v1::SceneExtended& e) {
  SceneExtension out;
  out.scene_id = e.scene_id();
  out.first_index = e.first_index();
  out.keyframe_times_s.assign(e.keyframe_times_s().begin(), e.keyframe_times_s().end());
  out.playback = proto::FromProto(e.playback());
  out.data = {e.data().live(), e.data().until_s(), e.data().rows()};
  out.received_server_time_s = e.received_server_time_s();
  return out;
}

// Pushes `item` onto a bounded queue; true when the oldest had to go.
template <typename T>
bool PushBounded(std::deque<T>& queue, T item, std::size_t max_queued) {
  queue.push_back(std::move(item));
  if (queue.size() <= max_queued) return false;
  queue.pop_front();
  return true;
}

}  // namespace

Status SpliceKeyframeTimes(std::vector<double>& times, std::uint32_t first_index, std::span<const double> tail) {
  if (first_index > times.size()) {
    return Status::InvalidArgument("scene extension from keyframe " + std::to_string(first_index) + ", but only " +
                                   std::to_string(times.size()) + " are held: an extension was missed");
  }
  const bool joins = tail.empty() || first_index == 0 || times[first_index - 1] < tail.front();
  if (!joins || !std::is_sorted(tail.begin(), tail.end(), std::less_equal<>())) {
    return Status::InvalidArgument("scene extension from keyframe " + std::to_string(first_index) +
                                   ": its times do not increase");
  }
  times.resize(first_index);
  times.insert(times.end(), tail.begin(), tail.end());
  return Status::Ok();
}

std::optional<KeyframePair> BracketKeyframes(std::span<const double> times_s, double t_s) {
  auto around = proto::BracketKeyframes(times_s, t_s);
  if (!around) return std::nullopt;
  return KeyframePair{around->before, around->after, static_cast<float>(around->mix)};
}

float MixBetween(double t0_s, double t1_s, double t_s) {
  return static_cast<float>(proto::MixBetween(t0_s, t1_s, t_s));
}

const KeyframeField* Keyframe::Field(std::string_view name) const {
  for (const auto& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

struct SceneClient::Impl {
  SceneClientOptions options;
  std::unique_ptr<internal::WireConnection> wire;

  mutable ts::Mutex mu;
  ts::CondVar pushed;
  std::deque<Keyframe> keyframes GUARDED_BY(mu);
  std::deque<SessionState> states GUARDED_BY(mu);
  std::deque<SceneExtension> extensions GUARDED_BY(mu);
  std::optional<ClockEstimate> estimate GUARDED_BY(mu);
  std::atomic<std::uint64_t> dropped{0};
  bool stopping GUARDED_BY(mu) = false;
  ts::CondVar stop_cv;
  std::thread resync;

  // The reader thread delivers into the members above: it stops before they go.
  ~Impl() {
    if (wire) wire->Close();
  }

  // On the reader thread.
  void OnPush(v1::Envelope message, Clock::time_point received, std::size_t bytes) {
    if (message.has_keyframe()) {
      auto keyframe = FromProto(message.keyframe());
      if (!keyframe.ok()) {
        ++dropped;
        return;
      }
      keyframe->wire_bytes = bytes;
      keyframe->received = received;
      if (options.on_keyframe) {
        options.on_keyframe(std::move(keyframe).value());
        return;
      }
      {
        ts::MutexLock lock(mu);
        if (PushBounded(keyframes, std::move(keyframe).value(), options.max_queued)) ++dropped;
      }
      pushed.notify_all();
    } else if (message.has_session_state()) {
      SessionState state = FromProto(message.session_state());
      if (options.on_session_state) {
        options.on_session_state(std::move(state));
        return;
      }
      {
        ts::MutexLock lock(mu);
        (void)PushBounded(states, std::move(state), options.max_queued);
      }
      pushed.notify_all();
    } else if (message.has_scene_extended()) {
      SceneExtension extension = FromProto(message.scene_extended());
      if (options.on_scene_extended) {
        options.on_scene_extended(std::move(extension));
        return;
      }
      {
        ts::MutexLock lock(mu);
        (void)PushBounded(extensions, std::move(extension), options.max_queued);
      }
      pushed.notify_all();
    }
  }

  void ResyncLoop() {
    ts::MutexLock lock(mu);
    while (!stopping) {
      stop_cv.wait_for(lock, options.clock_resync);
      if (stopping) return;
      lock.unlock();
      const bool usable = wire->broken().ok();
      if (usable) (void)Sync(std::max(1, options.clock_rounds / 2));
      lock.lock();
      if (!usable) return;
    }
  }

  Result<ClockEstimate> Sync(int rounds) {
    std::optional<ClockEstimate> best;
    for (int r = 0; r < std::max(1, rounds); ++r) {
      v1::Envelope request;
      const double t1 = Seconds(Clock::now());
      request.mutable_clock_sync_request()->set_client_send_s(t1);
      auto reply = wire->Call(std::move(request), v1::Envelope::kClockSyncReply, options.request_timeout);
      if (!reply.ok()) return reply.status();
      const auto& sync = reply->envelope.clock_sync_reply();
      const double t4 = Seconds(reply->received);
      const double t2 = sync.server_receive_s();
      const double t3 = sync.server_send_s();
      const double round_trip = (t4 - t1) - (t3 - t2);
      const double offset = ((t2 - t1) + (t3 - t4)) / 2;
      if (!best || round_trip < best->round_trip_s) best = ClockEstimate{offset, round_trip, 0};
    }
    best->samples = std::max(1, rounds);
    ts::MutexLock lock(mu);
    estimate = best;
    return *best;
  }
};

SceneClient::SceneClient(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SceneClient::~SceneClient() {
  {
    ts::MutexLock lock(impl_->mu);
    impl_->stopping = true;
  }
  impl_->stop_cv.notify_all();
  if (impl_->resync.joinable()) impl_->resync.join();
  if (impl_->wire) impl_->wire->Close();
}

Result<std::unique_ptr<SceneClient>> SceneClient::Connect(const std::string& host, std::uint16_t port,
                                                          SceneClientOptions options) {
  return Guarded([&]() -> Result<std::unique_ptr<SceneClient>> {
    auto impl = std::make_unique<Impl>();
    impl->options = std::move(options);
    internal::WireOptions wire_options;
    wire_options.client_name = impl->options.client_name;
    wire_options.token = impl->options.token;
    wire_options.connect_timeout = impl->options.connect_timeout;
    wire_options.tls = impl->options.tls;
    Impl* raw = impl.get();
    auto wire = internal::WireConnection::Open(
        host, port, wire_options,
        [raw](v1::Envelope m, Clock::time_point at, std::size_t bytes) { raw->OnPush(std::move(m), at, bytes); });
    if (!wire.ok()) return wire.status();
    impl->wire = std::move(wire).value();
    auto first = impl->Sync(impl->options.clock_rounds);
    if (!first.ok()) return first.status();
    if (impl->options.clock_resync.count() > 0) impl->resync = std::thread([raw] { raw->ResyncLoop(); });
    return std::unique_ptr<SceneClient>(new SceneClient(std::move(impl)));
  });
}

Result<SceneInfo> SceneClient::OpenScene(const SceneSpec& spec, double time_s, const std::string& session,
                                         double lookahead_s) {
  return Guarded([&]() -> Result<SceneInfo> {
    auto proto_spec = ToProto(spec);
    if (!proto_spec.ok()) return proto_spec.status();
    v1::Envelope e;
    auto* r = e.mutable_open_scene_request();
    *r->mutable_spec() = std::move(proto_spec).value();
    r->set_time_s(time_s);
    r->set_session(session);
    r->set_lookahead_s(lookahead_s);
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kOpenSceneReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    const auto& o = reply->envelope.open_scene_reply();
    return SceneInfo{o.scene_id(), o.spec_version(), FromProto(o.grid()),
                     std::vector<double>(o.keyframe_times_s().begin(), o.keyframe_times_s().end()),
                     FromProto(o.playback())};
  });
}

Result<SceneUpdate> SceneClient::UpdateScene(std::uint32_t scene_id, const SceneSpec& spec) {
  return Guarded([&]() -> Result<SceneUpdate> {
    auto proto_spec = ToProto(spec);
    if (!proto_spec.ok()) return proto_spec.status();
    v1::Envelope e;
    e.mutable_update_scene_request()->set_scene_id(scene_id);
    *e.mutable_update_scene_request()->mutable_spec() = std::move(proto_spec).value();
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kUpdateSceneReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    const auto& u = reply->envelope.update_scene_reply();
    return SceneUpdate{u.spec_version(), FromProto(u.grid())};
  });
}

Status SceneClient::CloseScene(std::uint32_t scene_id) {
  return Guarded([&]() -> Status {
    v1::Envelope e;
    e.mutable_close_scene_request()->set_scene_id(scene_id);
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kCloseSceneReply, impl_->options.request_timeout);
    return reply.ok() ? Status::Ok() : reply.status();
  });
}

Result<PlaybackState> SceneClient::Playback(std::uint32_t scene_id, const PlaybackCommand& command) {
  return Guarded([&]() -> Result<PlaybackState> {
    v1::Envelope e;
    e.mutable_playback_request()->set_scene_id(scene_id);
    SetPlaybackCommand(command, *e.mutable_playback_request());
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kPlaybackReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->envelope.playback_reply().playback());
  });
}

Result<PlaybackState> SceneClient::SessionPlayback(const std::string& session, const PlaybackCommand& command) {
  return Guarded([&]() -> Result<PlaybackState> {
    v1::Envelope e;
    e.mutable_playback_request()->set_session(session);
    SetPlaybackCommand(command, *e.mutable_playback_request());
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kPlaybackReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->envelope.playback_reply().playback());
  });
}

Result<SessionJoin> SceneClient::JoinSession(const std::string& session, const std::string& experiment, bool lead,
                                             Follow follow) {
  return Guarded([&]() -> Result<SessionJoin> {
    // A fresh estimate at join: this is when following the session's clock starts.
    auto synced = impl_->Sync(impl_->options.clock_rounds);
    if (!synced.ok()) return synced.status();
    v1::Envelope e;
    auto* r = e.mutable_join_session_request();
    r->set_session(session);
    r->set_experiment(experiment);
    r->set_lead(lead);
    r->set_follow(ToProto(follow));
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kJoinSessionReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    const auto& j = reply->envelope.join_session_reply();
    return SessionJoin{j.member_id(), j.leading(), FromProto(j.state())};
  });
}

Status SceneClient::LeaveSession(const std::string& session) {
  return Guarded([&]() -> Status {
    v1::Envelope e;
    e.mutable_leave_session_request()->set_session(session);
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kLeaveSessionReply, impl_->options.request_timeout);
    return reply.ok() ? Status::Ok() : reply.status();
  });
}

Result<std::uint64_t> SceneClient::SetCamera(const std::string& session, const CameraPose& camera) {
  return Guarded([&]() -> Result<std::uint64_t> {
    v1::Envelope e;
    auto* r = e.mutable_set_camera_request();
    r->set_session(session);
    *r->mutable_camera() = ToProto(camera);
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kSetCameraReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    return reply->envelope.set_camera_reply().camera_version();
  });
}

Result<SessionState> SceneClient::HandOver(const std::string& session, std::uint64_t to_member_id) {
  return Guarded([&]() -> Result<SessionState> {
    v1::Envelope e;
    e.mutable_hand_over_request()->set_session(session);
    e.mutable_hand_over_request()->set_to_member_id(to_member_id);
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kHandOverReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->envelope.hand_over_reply().state());
  });
}

Result<SessionState> SceneClient::SetFollow(const std::string& session, Follow follow) {
  return Guarded([&]() -> Result<SessionState> {
    v1::Envelope e;
    e.mutable_set_follow_request()->set_session(session);
    e.mutable_set_follow_request()->set_follow(ToProto(follow));
    auto reply = impl_->wire->Call(std::move(e), v1::Envelope::kSetFollowReply, impl_->options.request_timeout);
    if (!reply.ok()) return reply.status();
    return FromProto(reply->envelope.set_follow_reply().state());
  });
}

Result<ClockEstimate> SceneClient::SyncClock(int rounds) {
  return Guarded([&]() -> Result<ClockEstimate> { return impl_->Sync(rounds); });
}

std::optional<ClockEstimate> SceneClient::clock() const {
  ts::MutexLock lock(impl_->mu);
  return impl_->estimate;
}

double SceneClient::LocalNow() const { return Seconds(Clock::now()); }

double SceneClient::ServerNow() const {
  const auto estimate = clock();
  return LocalNow() + (estimate ? estimate->offset_s : 0.0);
}

double SceneClient::ExperimentTimeNow(const PlaybackState& state) const { return state.TimeAt(ServerNow()); }

std::optional<Keyframe> SceneClient::NextKeyframe(std::chrono::milliseconds timeout) {
  ts::MutexLock lock(impl_->mu);
  if (!impl_->pushed.wait_for(lock, timeout, [&]() REQUIRES(impl_->mu) { return !impl_->keyframes.empty(); })) return std::nullopt;
  Keyframe k = std::move(impl_->keyframes.front());
  impl_->keyframes.pop_front();
  return k;
}

std::optional<SessionState> SceneClient::NextSessionState(std::chrono::milliseconds timeout) {
  ts::MutexLock lock(impl_->mu);
  if (!impl_->pushed.wait_for(lock, timeout, [&]() REQUIRES(impl_->mu) { return !impl_->states.empty(); })) return std::nullopt;
  SessionState s = std::move(impl_->states.front());
  impl_->states.pop_front();
  return s;
}

std::optional<SceneExtension> SceneClient::NextSceneExtension(std::chrono::milliseconds timeout) {
  ts::MutexLock lock(impl_->mu);
  if (!impl_->pushed.wait_for(lock, timeout, [&]() REQUIRES(impl_->mu) { return !impl_->extensions.empty(); })) {
    return std::nullopt;
  }
  SceneExtension e = std::move(impl_->extensions.front());
  impl_->extensions.pop_front();
  return e;
}

std::uint64_t SceneClient::bytes_received() const { return impl_->wire->bytes_received(); }
std::uint64_t SceneClient::keyframes_dropped() const { return impl_->dropped.load(); }
const std::string& SceneClient::server_version() const { return impl_->wire->server_version(); }
const std::string& SceneClient::role() const { return impl_->wire->role(); }
Status SceneClient::status() const { return impl_->wire->broken(); }

}  // namespace ts::client
