#include "scene_stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "playback.h"
#include "session_camera.h"

namespace ts::viewer {
namespace {

// Keyframes kept on each side of the pair in use: enough to turn round without asking again, few
// enough that an hour-long record does not pile up (about 100 KB each at the default grid).
constexpr std::int64_t kKeepAround = 48;
// How often the keeper looks at the connection, and the backoff between reconnection attempts.
constexpr std::chrono::milliseconds kWatchEvery{50};
constexpr std::chrono::milliseconds kFirstRetry{100};
constexpr std::chrono::milliseconds kMaxRetry{2000};
constexpr std::chrono::milliseconds kCameraEvery{50};  // 20 Hz

std::string Address(const std::string& host, std::uint16_t port) { return host + ":" + std::to_string(port); }

}  // namespace

Result<std::unique_ptr<SceneStream>> SceneStream::Open(const std::string& host, std::uint16_t port,
                                                       const client::TlsOptions& tls,
                                                       const client::ExperimentMetadata& metadata,
                                                       client::Encoding encoding, double time_s,
                                                       const std::optional<StreamSession>& session,
                                                       std::ostream* log) {
  std::unique_ptr<SceneStream> stream(new SceneStream());
  stream->host_ = host;
  stream->port_ = port;
  stream->tls_ = tls;
  stream->session_ = session;
  stream->log_ = log != nullptr ? log : &std::cerr;
  stream->base_spec_ = ViewerSceneSpec(metadata, encoding);
  TS_RETURN_IF_ERROR(stream->Connect(stream->base_spec_, time_s));
  if (metadata.live) {
    const double now = stream->ServerNow();
    ts::MutexLock lock(stream->mutex_);
    // An extension may have come while the scene opened: it knows better.
    if (!stream->live_edge_) {
      // Rows stored between the metadata and the scene are in the scene's times.
      const double until_s =
          std::max(metadata.live->readings_until_s, stream->times_.empty() ? 0.0 : stream->times_.back());
      stream->live_edge_ = LiveEdge{true, until_s, metadata.live->readings_rows, std::nullopt, now};
    }
  }
  stream->keeper_ = std::thread([self = stream.get()] { self->Keep(); });
  return stream;
}

Status SceneStream::Connect(const client::SceneSpec& spec, double time_s) {
  client::SceneClientOptions options;
  options.client_name = "tunnelsight-viewer";
  options.tls = tls_;
  std::uint64_t connection = 0;
  {
    ts::MutexLock lock(mutex_);
    connection = ++connections_made_;
  }
  options.on_keyframe = [this, connection](client::Keyframe keyframe) { OnKeyframe(connection, std::move(keyframe)); };
  options.on_session_state = [this](client::SessionState state) { OnSessionState(std::move(state)); };
  options.on_scene_extended = [this, connection](client::SceneExtension extension) {
    OnSceneExtended(connection, std::move(extension));
  };
  auto connected = client::SceneClient::Connect(host_, port_, std::move(options));
  if (!connected.ok()) return connected.status();
  std::shared_ptr<client::SceneClient> fresh = std::move(*connected);
  std::optional<client::SessionJoin> join;
  if (session_) {
    auto joined = fresh->JoinSession(session_->name, spec.experiment, session_->lead, session_->follow);
    if (!joined.ok()) return joined.status();
    if (joined->leading && !session_->lead) {
      // A follower that came back before its lead would have created the session and lead it:
      // leave it for the lead to make, and try again later.
      (void)fresh->LeaveSession(session_->name);
      return Status::Unavailable("session " + session_->name + " is not there yet: waiting for its lead");
    }
    join = std::move(*joined);
  }
  auto info = fresh->OpenScene(spec, time_s, session_ ? session_->name : std::string());
  if (!info.ok()) return info.status();
  std::shared_ptr<client::SceneClient> old;
  {
    ts::MutexLock lock(mutex_);
    if (connection == 1) info_ = *info;  // Open's: a reconnection keeps the grid (a live scene may have no times)
    // A live experiment's times have grown since the first scene: the new scene's are the ones now.
    times_ = info->keyframe_times_s;
    scene_id_ = info->scene_id;
    spec_version_ = info->spec_version;
    connection_ = connection;
    // A new server counts versions afresh: its clock replaces the old one whatever the numbers.
    state_ = info->playback;
    if (join) {
      leading_ = join->leading;
      session_state_ = join->state;
      if (join->state.playback.version >= state_.version) state_ = join->state.playback;
    }
    // What the new scene sent while it was being opened, in its order: an extension drops the
    // keyframes before it that it renumbered, not those after it.
    if (pending_connection_ == connection) {
      for (auto& push : pending_) {
        if (auto* extension = std::get_if<client::SceneExtension>(&push)) {
          ApplyExtensionLocked(*extension);
        } else {
          auto& keyframe = std::get<std::shared_ptr<const ViewerKeyframe>>(push);
          keyframes_[keyframe->index] = std::move(keyframe);
        }
      }
    }
    pending_.clear();
    arrived_.notify_all();
    published_at_ = {};  // a lead sends its camera again at once
    old = std::exchange(client_, std::move(fresh));
  }
  return Status::Ok();  // `old` (a broken client) joins its reader thread here, outside the lock
}

// The keeper goes first (it reconnects), then the client and its reader thread, which calls
// OnKeyframe, before the members they use.
SceneStream::~SceneStream() {
  {
    ts::MutexLock lock(mutex_);
    stop_ = true;
  }
  keeper_wake_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  std::shared_ptr<client::SceneClient> client;
  {
    ts::MutexLock lock(mutex_);
    client = std::move(client_);
  }
  client.reset();
}

void SceneStream::Keep() {
  std::chrono::milliseconds retry = kFirstRetry;
  ts::MutexLock lock(mutex_);
  while (!stop_) {
    keeper_wake_.wait_for(lock, lost_ ? retry : kWatchEvery, [&] { return stop_; });
    if (stop_) break;
    std::shared_ptr<client::SceneClient> client = client_;
    if (!lost_) {
      lock.unlock();
      Status health = client->status();
      lock.lock();
      if (health.ok()) continue;
      // Frozen where it was shown: the picture stays, and the scene comes back at this time.
      lost_state_ = state_;
      lock.unlock();
      const double t_s = client->ExperimentTimeNow(lost_state_);
      lock.lock();
      lost_ = true;
      lost_time_s_ = t_s;
      lost_note_ = "lost the server at " + Address(host_, port_) + ": " + health.message() + "; retrying";
      *log_ << "tunnelsight-viewer: " << lost_note_ << std::endl;
      retry = kFirstRetry;
      continue;
    }
    client::SceneSpec spec = base_spec_;
    spec.fields.insert(spec.fields.end(), shown_fields_.begin(), shown_fields_.end());
    const double t_s = lost_time_s_;
    const client::PlaybackState was = lost_state_;
    lock.unlock();
    Status back = Connect(spec, t_s);
    if (back.ok()) back = Restore(was, t_s);
    lock.lock();
    if (!back.ok()) {
      retry = std::min(retry * 2, kMaxRetry);
      continue;
    }
    lost_ = false;
    lost_note_.clear();
    ++reconnections_;
    // The keyframes of the old connection: the bound pair stays with the drawer, the rest go. Those
    // the new one sent while it was being set up stay: the server will not send them again.
    for (auto it = keyframes_.begin(); it != keyframes_.end();)
      it = it->second->connection != connection_ ? keyframes_.erase(it) : std::next(it);
    *log_ << fmt::format("tunnelsight-viewer: reconnected to {} at t = {:.3f} s", Address(host_, port_), t_s)
          << std::endl;
  }
}

Status SceneStream::Restore(const client::PlaybackState& was, double time_s) {
  std::shared_ptr<client::SceneClient> client = Client();
  const bool lead = leading();
  if (session_ && !lead) return Status::Ok();  // the lead restores the session's clock
  std::vector<client::PlaybackCommand> commands;
  if (session_) commands.push_back(client::PlaybackCommand::Seek(time_s));  // a fresh session starts at 0
  if (was.speed != 1) commands.push_back(client::PlaybackCommand::Speed(was.speed));
  if (was.loop) commands.push_back(client::PlaybackCommand::Loop(true));
  if (was.playing) commands.push_back(client::PlaybackCommand::Play());
  // Last: every other command leaves the live edge.
  if (was.live) commands.push_back(client::PlaybackCommand::GoLive());
  std::uint32_t scene_id = 0;
  std::optional<client::CameraPose> camera;
  {
    ts::MutexLock lock(mutex_);
    scene_id = scene_id_;
    camera = published_;
  }
  for (const auto& command : commands) {
    auto state = session_ ? client->SessionPlayback(session_->name, command) : client->Playback(scene_id, command);
    if (!state.ok()) return state.status();
    ts::MutexLock lock(mutex_);
    if (state->version >= state_.version) state_ = *state;
  }
  if (camera) {
    auto sent = client->SetCamera(session_->name, *camera);
    if (!sent.ok()) return sent.status();
  }
  return Status::Ok();
}

void SceneStream::OnKeyframe(std::uint64_t connection, client::Keyframe keyframe) {
  auto converted = ToViewerKeyframe(keyframe);
  if (converted.ok()) converted->connection = connection;
  ts::MutexLock lock(mutex_);
  if (connection < connection_) return;  // from a connection given up
  if (keyframe.playback.version > state_.version) state_ = keyframe.playback;
  // Made for the spec before the last ShowFields (a newer connection's versions count afresh).
  if (connection == connection_ && keyframe.spec_version < spec_version_) return;
  if (!converted.ok()) {
    last_error_ = converted.status().message();
    return;
  }
  auto held = std::make_shared<const ViewerKeyframe>(std::move(*converted));
  if (connection > connection_) {
    PendLocked(connection, std::move(held));
    return;
  }
  keyframes_[keyframe.index] = std::move(held);
  arrived_.notify_all();
}

void SceneStream::PendLocked(std::uint64_t connection, Pending push) {
  if (pending_connection_ != connection) pending_.clear();  // an attempt given up before it opened
  pending_connection_ = connection;
  pending_.push_back(std::move(push));
}

void SceneStream::OnSceneExtended(std::uint64_t connection, client::SceneExtension extension) {
  ts::MutexLock lock(mutex_);
  if (connection < connection_) return;  // from a connection given up
  if (connection > connection_) {
    PendLocked(connection, std::move(extension));
    return;
  }
  ApplyExtensionLocked(extension);
  arrived_.notify_all();
}

void SceneStream::ApplyExtensionLocked(const client::SceneExtension& extension) {
  if (extension.scene_id != scene_id_) return;
  if (Status spliced = client::SpliceKeyframeTimes(times_, extension.first_index, extension.keyframe_times_s);
      !spliced.ok()) {
    last_error_ = spliced.message();
    return;
  }
  DropFromIndex(keyframes_, extension.first_index);
  state_ = ExtendedClock(state_, extension.playback);
  live_edge_ = EdgeOf(extension);
}

void SceneStream::OnSessionState(client::SessionState state) {
  ts::MutexLock lock(mutex_);
  if (state.playback.version > state_.version) state_ = state.playback;
  session_state_ = std::move(state);  // pushed in order: the newest
}

std::shared_ptr<client::SceneClient> SceneStream::Client() const {
  ts::MutexLock lock(mutex_);
  return client_;
}

Status SceneStream::ShowField(const std::string& field) {
  return ShowFields(field.empty() ? std::vector<std::string>{} : std::vector<std::string>{field});
}

Status SceneStream::ShowFields(const std::vector<std::string>& fields) {
  std::uint32_t scene_id = 0;
  {
    ts::MutexLock lock(mutex_);
    if (lost_) return Status::Unavailable(lost_note_);
    scene_id = scene_id_;
  }
  client::SceneSpec spec = base_spec_;
  std::vector<std::string> extra;
  for (const std::string& field : fields) {
    if (field.empty() || std::find(spec.fields.begin(), spec.fields.end(), field) != spec.fields.end()) continue;
    spec.fields.push_back(field);
    extra.push_back(field);
  }
  auto update = Client()->UpdateScene(scene_id, spec);
  if (!update.ok()) return update.status();
  ts::MutexLock lock(mutex_);
  shown_fields_ = std::move(extra);
  if (update->spec_version > spec_version_) {
    spec_version_ = update->spec_version;
    for (auto it = keyframes_.begin(); it != keyframes_.end();) {
      it = it->second->spec_version < spec_version_ ? keyframes_.erase(it) : std::next(it);
    }
  }
  return Status::Ok();
}

Status SceneStream::Control(const client::PlaybackCommand& command) {
  std::uint32_t scene_id = 0;
  {
    ts::MutexLock lock(mutex_);
    if (lost_) return Status::Unavailable(lost_note_);
    if (session_ && !leading_) {
      return Status::PermissionDenied("following session " + session_->name + ": its lead drives the clock");
    }
    scene_id = scene_id_;
  }
  auto client = Client();
  auto state = session_ ? client->SessionPlayback(session_->name, command) : client->Playback(scene_id, command);
  if (!state.ok()) return state.status();
  ts::MutexLock lock(mutex_);
  if (state->version >= state_.version) state_ = *state;
  return Status::Ok();
}

double SceneStream::TimeNow() const {
  {
    ts::MutexLock lock(mutex_);
    if (lost_) return lost_time_s_;
  }
  return Client()->ExperimentTimeNow(playback());
}

client::PlaybackState SceneStream::playback() const {
  ts::MutexLock lock(mutex_);
  if (!lost_) return state_;
  client::PlaybackState frozen = lost_state_;
  frozen.time_s = lost_time_s_;
  frozen.playing = false;
  frozen.live = false;  // held where it was, not at an end that no longer grows
  return frozen;
}

std::vector<double> SceneStream::keyframe_times_s() const {
  ts::MutexLock lock(mutex_);
  return times_;
}

std::optional<LiveEdge> SceneStream::live_edge() const {
  ts::MutexLock lock(mutex_);
  return live_edge_;
}

double SceneStream::ServerNow() const { return Client()->ServerNow(); }

bool SceneStream::HasPairLocked(double t_s) const {
  auto pair = BracketKeyframes(times_, t_s);
  if (!pair) return false;
  return keyframes_.count(static_cast<std::uint32_t>(pair->before)) > 0 &&
         keyframes_.count(static_cast<std::uint32_t>(pair->after)) > 0;
}

std::optional<KeyframePairView> SceneStream::PairAt(double t_s) {
  ts::MutexLock lock(mutex_);
  auto pair = BracketKeyframes(times_, t_s);
  if (!pair) return std::nullopt;
  const auto centre = static_cast<std::int64_t>(pair->before);
  for (auto it = keyframes_.begin(); it != keyframes_.end();) {
    const bool far = std::llabs(static_cast<std::int64_t>(it->first) - centre) > kKeepAround;
    it = far ? keyframes_.erase(it) : std::next(it);
  }
  auto before = keyframes_.find(static_cast<std::uint32_t>(pair->before));
  auto after = keyframes_.find(static_cast<std::uint32_t>(pair->after));
  if (before == keyframes_.end() || after == keyframes_.end()) return std::nullopt;
  return KeyframePairView{before->second, after->second, pair->mix};
}

Status SceneStream::SeekAndWait(double t_s, std::chrono::milliseconds timeout) {
  bool follower = false, live = false;
  {
    ts::MutexLock lock(mutex_);
    if (HasPairLocked(t_s)) return Status::Ok();
    follower = session_ && !leading_;
    live = state_.live;
  }
  if (live) return WaitForLiveEdge(timeout).status();
  // A follower cannot seek: the session's clock is there already, its keyframes on the way.
  if (!follower) TS_RETURN_IF_ERROR(Control(client::PlaybackCommand::Seek(t_s)));
  auto client = Client();
  ts::MutexLock lock(mutex_);
  if (arrived_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return HasPairLocked(t_s) || !client->status().ok(); }) &&
      HasPairLocked(t_s)) {
    return Status::Ok();
  }
  if (!client->status().ok()) return client->status();
  return Status::Unavailable("the keyframes around t = " + std::to_string(t_s) + " s did not arrive within " +
                             std::to_string(timeout.count()) + " ms");
}

Result<double> SceneStream::WaitForLiveEdge(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto client = Client();
  ts::MutexLock lock(mutex_);
  while (true) {
    // The clock's own time: its end while it rides the edge (no server clock needed).
    const double t_s = lost_ ? lost_time_s_ : state_.TimeAt(0);
    if (state_.live && HasPairLocked(t_s)) return t_s;
    if (!client->status().ok()) return client->status();
    if (!state_.live) return Status::InvalidArgument("the clock does not ride the live edge");
    // Woken by each keyframe and extension; the end may have moved on meanwhile.
    if (arrived_.wait_until(lock, deadline) == std::cv_status::timeout) {
      return Status::Unavailable("the keyframes at the live edge (t = " + std::to_string(t_s) +
                                 " s) did not arrive within " + std::to_string(timeout.count()) + " ms");
    }
  }
}

std::size_t SceneStream::held_keyframes() const {
  ts::MutexLock lock(mutex_);
  return keyframes_.size();
}

std::string SceneStream::last_error() const {
  ts::MutexLock lock(mutex_);
  return last_error_;
}

bool SceneStream::leading() const {
  ts::MutexLock lock(mutex_);
  return leading_;
}

std::optional<client::SessionState> SceneStream::session_state() const {
  ts::MutexLock lock(mutex_);
  return session_state_;
}

Status SceneStream::PublishCamera(const client::CameraPose& pose) {
  const auto now = std::chrono::steady_clock::now();
  {
    ts::MutexLock lock(mutex_);
    if (!session_ || !leading_ || lost_) return Status::Ok();
    if (published_ && (!PoseMoved(*published_, pose) || now - published_at_ < kCameraEvery)) return Status::Ok();
  }
  auto sent = Client()->SetCamera(session_->name, pose);
  if (!sent.ok()) return sent.status();
  ts::MutexLock lock(mutex_);
  published_ = pose;
  published_at_ = now;
  return Status::Ok();
}

bool SceneStream::lost() const {
  ts::MutexLock lock(mutex_);
  return lost_;
}

std::string SceneStream::lost_note() const {
  ts::MutexLock lock(mutex_);
  return lost_note_;
}

int SceneStream::reconnections() const {
  ts::MutexLock lock(mutex_);
  return reconnections_;
}

}  // namespace ts::viewer
