// StreamConnection: choosing the keyframes a scene's clock needs, computing them through the
// frame cache and pushing them (Evaluate, Issue, PushKeyframe and the completions).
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

using internal::kBusyRecheckS;
using internal::kPrefetch;
using internal::SceneKey;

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
  const double now = shared_->now();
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
    FrameCache::Request ahead{scene.model, scene.plan.fields,  scene.plan.nearest_sensor, scene.plan.grid,
                              0,           scene.plan.encoding};
    for (std::size_t i = 1; i < missing.size() && i <= kPrefetch; ++i) {
      ahead.time_s = scene.times[missing[i]];
      shared_->frames.Prefetch(ahead);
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
  if (auto records = shared_->frames.TryGet(request)) {
    PushKeyframe(scene, *scene.pending, *records);
    return;
  }
  shared_->frames.Get(request, [weak = weak_from_this(), id = scene.id, issue](Result<FrameCache::Records> records) {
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
  auto bytes = KeyframeFrameHead(head, records, shared_->options.limits.max_message_bytes);
  if (!bytes.ok()) {
    // Cannot be sent: skipped (counted as held) rather than retried for ever.
    scene.sent.Insert(index);
    scene.pending.reset();
    Evaluate(scene);
    return;
  }
  const std::uint32_t scene_id = scene.id;
  const std::uint64_t spec_version = scene.spec_version;
  const double time_s = scene.times[index];
  channel_->PushParts(
      SceneKey(scene_id), std::move(bytes).value(), records,
      pending.prompt ? net::PushLane::kPrompt : net::PushLane::kBulk,
      [weak = weak_from_this(), scene_id, issue, index] {
        if (auto self = weak.lock()) self->OnStarted(scene_id, issue, index);
      },
      [weak = weak_from_this(), scene_id, issue, index, time_s, spec_version](net::PushOutcome outcome) {
        if (auto self = weak.lock()) self->OnPushed(scene_id, issue, index, time_s, spec_version, outcome);
      });
}

void StreamConnection::ScheduleTick(Scene& scene, double delay_s) {
  const auto when = Ticker::Clock::now() + std::chrono::duration_cast<Ticker::Clock::duration>(
                                               std::chrono::duration<double>(std::max(0.0, delay_s)));
  if (scene.tick_at && *scene.tick_at <= when) return;
  scene.tick_at = when;
  // The ticker holds no strong reference and does no work itself: it books the wake-up on a worker.
  shared_->ticker.At(when, [weak = weak_from_this(), id = scene.id, post = shared_->post] {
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

void StreamConnection::OnPushed(std::uint32_t scene_id, std::uint64_t issue, std::uint32_t index, double time_s,
                                std::uint64_t spec_version, net::PushOutcome outcome) {
  if (outcome == net::PushOutcome::kWritten) ++shared_->keyframes_sent;
  if (outcome == net::PushOutcome::kDropped) return;  // the connection is closing: nothing more goes out
  ts::MutexLock lock(mu_);
  auto it = scenes_.find(scene_id);
  if (closed_ || it == scenes_.end()) return;
  Scene& s = it->second;
  // A live record whose times were spliced since (a late row) has another time at `index` now: the
  // keyframe sent is not the one the client wants there.
  const bool same_time = index < s.times.size() && s.times[index] == time_s;
  if (outcome == net::PushOutcome::kWritten && s.spec_version == spec_version && same_time) s.sent.Insert(index);
  if (s.pending && s.pending->issue == issue) s.pending.reset();
  std::erase_if(s.writing, [&](const Scene::Written& w) { return w.issue == issue; });
  // One still pending is followed by its own start or completion, which evaluates then (with the
  // session's writes, at once: a write's completion starts the next one first).
  if (!s.pending) Evaluate(s);
}

}  // namespace ts::stream
