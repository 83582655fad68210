#include "scene_stream.h"

#include <algorithm>
#include <cstdlib>

#include "playback.h"

namespace ts::viewer {
namespace {

// Keyframes kept on each side of the pair in use: enough to turn round without asking again, few
// enough that an hour-long record does not pile up (about 100 KB each at the default grid).
constexpr std::int64_t kKeepAround = 48;

}  // namespace

Result<std::unique_ptr<SceneStream>> SceneStream::Open(const std::string& host, std::uint16_t port,
                                                       const client::TlsOptions& tls,
                                                       const client::ExperimentMetadata& metadata,
                                                       client::Encoding encoding, double time_s) {
  std::unique_ptr<SceneStream> stream(new SceneStream());
  client::SceneClientOptions options;
  options.client_name = "tunnelsight-viewer";
  options.tls = tls;
  SceneStream* self = stream.get();
  options.on_keyframe = [self](client::Keyframe keyframe) { self->OnKeyframe(std::move(keyframe)); };
  auto connected = client::SceneClient::Connect(host, port, std::move(options));
  if (!connected.ok()) return connected.status();
  stream->client_ = std::move(*connected);
  stream->base_spec_ = ViewerSceneSpec(metadata, encoding);
  auto info = stream->client_->OpenScene(stream->base_spec_, time_s);
  if (!info.ok()) return info.status();
  std::lock_guard lock(stream->mutex_);
  stream->info_ = std::move(*info);
  stream->spec_version_ = stream->info_.spec_version;
  if (stream->info_.playback.version >= stream->state_.version) stream->state_ = stream->info_.playback;
  return stream;
}

// The client (and its reader thread, which calls OnKeyframe) goes before the members it uses.
SceneStream::~SceneStream() { client_.reset(); }

void SceneStream::OnKeyframe(client::Keyframe keyframe) {
  auto converted = ToViewerKeyframe(keyframe);
  std::lock_guard lock(mutex_);
  if (keyframe.playback.version > state_.version) state_ = keyframe.playback;
  if (keyframe.spec_version < spec_version_) return;  // made for the spec before the last ShowField
  if (!converted.ok()) {
    last_error_ = converted.status().message();
    return;
  }
  keyframes_[keyframe.index] = std::make_shared<const ViewerKeyframe>(std::move(*converted));
  arrived_.notify_all();
}

Status SceneStream::ShowField(const std::string& field) {
  client::SceneSpec spec = base_spec_;
  if (!field.empty() && std::find(spec.fields.begin(), spec.fields.end(), field) == spec.fields.end()) {
    spec.fields.push_back(field);
  }
  auto update = client_->UpdateScene(info_.scene_id, spec);
  if (!update.ok()) return update.status();
  std::lock_guard lock(mutex_);
  if (update->spec_version > spec_version_) {
    spec_version_ = update->spec_version;
    for (auto it = keyframes_.begin(); it != keyframes_.end();) {
      it = it->second->spec_version < spec_version_ ? keyframes_.erase(it) : std::next(it);
    }
  }
  return Status::Ok();
}

Status SceneStream::Control(const client::PlaybackCommand& command) {
  auto state = client_->Playback(info_.scene_id, command);
  if (!state.ok()) return state.status();
  std::lock_guard lock(mutex_);
  if (state->version >= state_.version) state_ = *state;
  return Status::Ok();
}

double SceneStream::TimeNow() const { return client_->ExperimentTimeNow(playback()); }

client::PlaybackState SceneStream::playback() const {
  std::lock_guard lock(mutex_);
  return state_;
}

bool SceneStream::HasPairLocked(double t_s) const {
  auto pair = Bracket(info_.keyframe_times_s, t_s);
  if (!pair) return false;
  return keyframes_.count(static_cast<std::uint32_t>(pair->before)) > 0 &&
         keyframes_.count(static_cast<std::uint32_t>(pair->after)) > 0;
}

std::optional<KeyframePairView> SceneStream::PairAt(double t_s) {
  auto pair = Bracket(info_.keyframe_times_s, t_s);
  if (!pair) return std::nullopt;
  std::lock_guard lock(mutex_);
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
  {
    std::lock_guard lock(mutex_);
    if (HasPairLocked(t_s)) return Status::Ok();
  }
  TS_RETURN_IF_ERROR(Control(client::PlaybackCommand::Seek(t_s)));
  std::unique_lock lock(mutex_);
  if (arrived_.wait_for(lock, timeout, [&] { return HasPairLocked(t_s) || !client_->status().ok(); }) &&
      HasPairLocked(t_s)) {
    return Status::Ok();
  }
  if (!client_->status().ok()) return client_->status();
  return Status::Unavailable("the keyframes around t = " + std::to_string(t_s) + " s did not arrive within " +
                             std::to_string(timeout.count()) + " ms");
}

std::size_t SceneStream::held_keyframes() const {
  std::lock_guard lock(mutex_);
  return keyframes_.size();
}

std::string SceneStream::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

}  // namespace ts::viewer
