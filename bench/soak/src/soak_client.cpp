#include "soak_client.h"

#include <cmath>
#include <memory>
#include <random>
#include <thread>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"

namespace ts::soak {

void ErrorLog::Add(int client, std::string operation, std::string message) {
  const double at = std::chrono::duration<double>(Clock::now() - start_).count();
  std::lock_guard lock(mu_);
  errors_.push_back({at, client, std::move(operation), std::move(message)});
}

std::vector<ErrorRecord> ErrorLog::Snapshot() const {
  std::lock_guard lock(mu_);
  return errors_;
}

std::size_t ErrorLog::size() const {
  std::lock_guard lock(mu_);
  return errors_.size();
}

const char* QueryName(int kind) {
  static const char* const kNames[] = {"probe", "visibility", "dose"};
  return kNames[kind];
}

void LatencyLog::Add(double ms) {
  std::lock_guard lock(mu_);
  interval_.push_back(ms);
  all_.push_back(ms);
}

std::vector<double> LatencyLog::Take() {
  std::lock_guard lock(mu_);
  return std::exchange(interval_, {});
}

std::vector<double> LatencyLog::All() const {
  std::lock_guard lock(mu_);
  return all_;
}

namespace {

using namespace std::chrono_literals;

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

// Sends one query of `kind` at a random time; the server's error, if any.
Status Ask(client::Client& c, int kind, const Target& t, std::mt19937& rng) {
  std::uniform_real_distribution<double> when(t.start_s, t.end_s), along(0.05 * t.tunnel_m[0], 0.95 * t.tunnel_m[0]);
  const double z = std::min(1.8, 0.5 * t.tunnel_m[2]);
  if (kind == kProbe) {
    client::ProbeRequest r;
    r.experiment = t.experiment;
    r.time_s = when(rng);
    r.fields = {"temperature", "co", "visibility"};
    for (int i = 0; i < 10; ++i) r.points.push_back({along(rng), 0, z});
    return c.Probe(r).status();
  }
  if (kind == kVisibility) {
    client::VisibilityRequest r;
    r.experiment = t.experiment;
    r.time_s = when(rng);
    r.from_m = {along(rng), 0, z};
    r.direction = {rng() % 2 ? 1.0 : -1.0, 0, 0};
    return c.Visibility(r).status();
  }
  client::DoseRequest r;
  r.experiment = t.experiment;
  const double x0 = along(rng);
  const double x1 = std::clamp(x0 + (rng() % 2 ? 200.0 : -200.0), 0.0, t.tunnel_m[0]);
  r.waypoints = {{{x0, 0, z}, std::nullopt}, {{x1, 0, z}, std::nullopt}};
  r.speed_m_s = 1.2;
  r.start_time_s = std::uniform_real_distribution<double>(t.start_s, std::max(t.start_s, t.end_s - 200))(rng);
  return c.Dose(r).status();
}

}  // namespace

double SoakClient::since_keyframe_s() const { return static_cast<double>(NowNs() - last_keyframe_ns_.load()) * 1e-9; }

void SoakClient::Run(const std::atomic<bool>& stop) {
  std::mt19937 rng(static_cast<unsigned>(index_ + 1));
  std::unique_ptr<client::SceneClient> scenes;
  std::unique_ptr<client::Client> queries;
  client::SceneSpec spec;
  spec.experiment = target_.experiment;
  spec.fields = {"temperature", "co"};
  spec.nx = flags_.nx;
  spec.ny = flags_.ny;
  spec.nz = flags_.nz;
  const std::size_t points = static_cast<std::size_t>(spec.nx) * spec.ny * spec.nz;
  auto open_stream = [&]() -> Status {
    client::SceneClientOptions options;
    options.client_name = "ts_soak-" + std::to_string(index_);
    options.on_keyframe = [this, points](client::Keyframe k) {
      // The callback runs on the reader thread: count and check, nothing more.
      bool whole = k.fields.size() == 2;
      for (const auto& f : k.fields) whole = whole && f.values.size() == points;
      if (!whole) errors_.Add(index_, "stream", "keyframe " + std::to_string(k.index) + " does not fill the grid");
      counters_.keyframes++;
      counters_.keyframe_bytes += k.wire_bytes;
      const std::int64_t now = NowNs(), gap = now - last_keyframe_ns_.exchange(now);
      if (gap > counters_.longest_gap_ns.load()) counters_.longest_gap_ns = gap;
      if (stalled_.exchange(false)) counters_.recoveries++;
    };
    last_keyframe_ns_ = NowNs();  // the first gap counts from here: keyframes may come before OpenScene returns
    auto c = client::SceneClient::Connect(target_.host, target_.port, options);
    if (!c.ok()) return c.status();
    scenes = std::move(c).value();
    const double offset = std::fmod(index_ * 97.0, std::max(1.0, target_.end_s - target_.start_s));
    auto info = scenes->OpenScene(spec, target_.start_s + offset);
    if (!info.ok()) return info.status();
    for (const auto& command : {client::PlaybackCommand::Loop(true), client::PlaybackCommand::Speed(flags_.speed),
                                client::PlaybackCommand::Play()}) {
      auto p = scenes->Playback(info->scene_id, command);
      if (!p.ok()) return p.status();
    }
    last_keyframe_ns_ = NowNs();
    return Status::Ok();
  };
  auto open_queries = [&]() -> Status {
    auto c = client::Client::Connect(target_.host, target_.port);
    if (!c.ok()) return c.status();
    queries = std::move(c).value();
    return Status::Ok();
  };
  bool first = true;
  std::int64_t last_stall_check_ns = 0;  // when the latest stall was recorded
  for (int kind = 0; !stop.load(); kind = (kind + 1) % kQueryKinds) {
    if (!scenes || !scenes->status().ok()) {
      if (scenes) errors_.Add(index_, "stream", scenes->status().ToString());
      if (!first) counters_.reconnects++;
      scenes.reset();
      if (Status s = open_stream(); !s.ok()) {
        errors_.Add(index_, "connect", "stream: " + s.ToString());
        scenes.reset();
        std::this_thread::sleep_for(1s);
        continue;
      }
    }
    if (NowNs() - std::max(last_keyframe_ns_.load(), last_stall_check_ns) > std::chrono::nanoseconds(10s).count()) {
      errors_.Add(index_, "stream", "no keyframe for 10 s while playing");
      counters_.stalls++;
      stalled_ = true;
      // Only the check restarts: the gap measured at the next keyframe stays the whole one.
      last_stall_check_ns = NowNs();
    }
    if (!queries) {
      if (!first) counters_.reconnects++;
      if (Status s = open_queries(); !s.ok()) {
        errors_.Add(index_, "connect", "queries: " + s.ToString());
        std::this_thread::sleep_for(1s);
        continue;
      }
    }
    first = false;
    const auto asked = Clock::now();
    const Status s = Ask(*queries, kind, target_, rng);
    latencies_.Add(std::chrono::duration<double, std::milli>(Clock::now() - asked).count());
    if (s.ok()) {
      counters_.queries[kind]++;
    } else {
      errors_.Add(index_, QueryName(kind), s.ToString());
      if (s.code() == StatusCode::kUnavailable) queries.reset();
    }
    std::this_thread::sleep_for(flags_.query_every);
  }
}

}  // namespace ts::soak
