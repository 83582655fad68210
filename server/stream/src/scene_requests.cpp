// StreamConnection: the scene requests (open, update, close, playback).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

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
using internal::NoScene;

v1::Envelope StreamConnection::OpenScene(const v1::OpenSceneRequest& request, After& after) {
  const v1::SceneSpec& spec = request.spec();
  if (spec.experiment().empty())
    return Error(Status::InvalidArgument("the scene names no experiment"), "spec.experiment");
  auto experiment = shared_->experiments.Get(spec.experiment());
  if (!experiment.ok()) {
    if (experiment.status().code() == StatusCode::kNotFound) {
      return Error(Status::NotFound("no experiment named '" + spec.experiment() + "'"), "spec.experiment");
    }
    return Error(experiment.status(), "spec.experiment");
  }
  auto checked = CheckSceneSpec(spec, (*experiment)->info.tunnel, shared_->options.limits);
  if (!checked.ok()) return Error(checked.status());
  ScenePlan plan = std::move(checked.value());
  double lookahead = request.lookahead_s();
  if (!std::isfinite(lookahead) || lookahead < 0 || lookahead > shared_->options.max_lookahead_s) {
    return Error(Status::InvalidArgument("lookahead_s must be between 0 and " +
                                         std::to_string(shared_->options.max_lookahead_s) + " s"),
                 "lookahead_s");
  }
  if (lookahead == 0) lookahead = shared_->options.default_lookahead_s;
  if (request.session().empty() && !std::isfinite(request.time_s())) {
    return Error(Status::InvalidArgument("time_s must be finite"), "time_s");
  }
  auto model = shared_->models.Get(*experiment, plan.method);
  if (!model.ok()) return Error(model.status(), "spec.experiment");  // its [derivation] table

  const core::Range span = core::RecordSpan(**experiment);
  std::vector<double> times = service::KeyframeTimes(**experiment);
  auto live = shared_->service.IsLive(spec.experiment());

  ts::MutexLock lock(mu_);
  if (closed_) return Error(Status::Unavailable("the connection is closing"), "");
  if (scenes_.size() >= shared_->options.max_scenes_per_connection) {
    return Error(Status::ResourceExhausted("a connection may hold at most " +
                                           std::to_string(shared_->options.max_scenes_per_connection) +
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
  scene.own =
      PlaybackClock(span.min, span.max, request.session().empty() ? request.time_s() : span.min, shared_->now());
  scene.plan = std::move(plan);
  scene.model = std::move(model).value();
  scene.times = std::move(times);
  scene.live = live;
  scene.sent.Reset(scene.times.size());
  scene.lookahead_s = lookahead;
  Scene& s = scenes_.emplace(scene.id, std::move(scene)).first->second;
  ++shared_->scenes;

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
      return Error(NoScene(request.scene_id()));
    }
    if (request.spec().experiment() != it->second.plan.experiment) {
      return Error(Status::InvalidArgument("a scene stays on its experiment '" + it->second.plan.experiment +
                                           "': open another scene for '" + request.spec().experiment() + "'"),
                   "spec.experiment");
    }
    experiment = it->second.model->experiment;
  }
  auto checked = CheckSceneSpec(request.spec(), experiment->info.tunnel, shared_->options.limits);
  if (!checked.ok()) return Error(checked.status());
  ScenePlan plan = std::move(checked.value());
  auto model = shared_->models.Get(experiment, plan.method);
  if (!model.ok()) return Error(model.status(), "spec.experiment");

  ts::MutexLock lock(mu_);
  auto it = scenes_.find(request.scene_id());
  if (it == scenes_.end()) {
    return Error(NoScene(request.scene_id()));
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

void StreamConnection::OnLive(const LiveUpdate& update) {
  // The models of the new copy, one per method in use, built (or found) outside the lock.
  std::set<core::InterpolationMethod> methods;
  {
    ts::MutexLock lock(mu_);
    if (closed_) return;
    for (const auto& [id, scene] : scenes_) {
      if (scene.plan.experiment == update.experiment && scene.live_sequence < update.sequence)
        methods.insert(scene.plan.method);
    }
  }
  if (methods.empty()) return;
  std::map<core::InterpolationMethod, service::FieldModelCache::Entry> models;
  for (core::InterpolationMethod m : methods) {
    auto model = shared_->models.Get(update.copy, m);
    if (model.ok()) models.emplace(m, std::move(model).value());
  }
  ts::MutexLock lock(mu_);
  if (closed_) return;
  const double now = shared_->now();
  for (auto& [id, scene] : scenes_) {
    if (scene.plan.experiment != update.experiment || scene.live_sequence >= update.sequence) continue;
    auto model = models.find(scene.plan.method);
    if (model == models.end()) continue;  // its method changed meanwhile: the next publication moves it
    scene.live_sequence = update.sequence;
    const auto first =
        static_cast<std::uint32_t>(std::mismatch(scene.times.begin(), scene.times.end(),
                                                 update.keyframe_times_s.begin(), update.keyframe_times_s.end())
                                       .first -
                                   scene.times.begin());
    const bool same =
        first == scene.times.size() && first == update.keyframe_times_s.size() && scene.live == update.live;
    scene.model = model->second;
    if (same) continue;  // a copy with the times the scene has (one it opened on): nothing to tell
    scene.times = update.keyframe_times_s;
    scene.live = update.live;
    scene.sent.Regrow(scene.times.size(), first);
    if (scene.pending && scene.pending->index >= first) scene.pending.reset();
    scene.own.Extend(update.start_s, update.end_s, update.live, now);
    PushExtended(scene, first, update);
    Evaluate(scene);
  }
}

void StreamConnection::PushExtended(const Scene& scene, std::uint32_t first_index, const LiveUpdate& update) {
  v1::Envelope push;
  auto* out = push.mutable_scene_extended();
  out->set_scene_id(scene.id);
  out->set_first_index(first_index);
  for (std::size_t i = first_index; i < scene.times.size(); ++i) out->add_keyframe_times_s(scene.times[i]);
  *out->mutable_playback() = ToProto(ClockOf(scene));
  out->mutable_data()->set_live(update.live);
  out->mutable_data()->set_until_s(update.end_s);
  const auto& sensors = update.copy->sensors;
  out->mutable_data()->set_rows(sensors.empty() ? 0 : static_cast<std::int64_t>(sensors[0].series.times_s.size()));
  out->set_received_server_time_s(update.received_server_time_s);
  // A key of its own: an extension is never replaced by the next (each carries only what changed).
  channel_->Push("extended:" + std::to_string(scene.id) + ":" + std::to_string(update.sequence), push, nullptr);
}

v1::Envelope StreamConnection::CloseScene(const v1::CloseSceneRequest& request) {
  ts::MutexLock lock(mu_);
  if (scenes_.erase(request.scene_id()) == 0) {
    return Error(NoScene(request.scene_id()));
  }
  --shared_->scenes;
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
    auto state = shared_->hub.Playback(request.session(), member.value(), action.value());
    if (!state.ok()) return Error(state.status());
    *reply.mutable_playback_reply()->mutable_playback() = ToProto(state.value());
    return reply;
  }
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(request.scene_id());
  if (it == scenes_.end()) {
    return Error(NoScene(request.scene_id()));
  }
  Scene& s = it->second;
  if (Following(s)) {
    return Error(Status::InvalidArgument("scene " + std::to_string(s.id) + " follows session '" + s.session +
                                         "': control the session (PlaybackRequest.session) or detach first"),
                 "scene_id");
  }
  auto applied = Apply(s.own, action.value(), s.times, s.live, shared_->now());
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

}  // namespace ts::stream
