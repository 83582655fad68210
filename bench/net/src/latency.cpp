#include "latency.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <random>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"

namespace ts::bench {
namespace {

using Clock = std::chrono::steady_clock;

double Millis(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// Keyframe arrivals, told by the SceneClient's reader thread.
struct Arrivals {
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::pair<std::uint32_t, Clock::time_point>> log;

  void Add(std::uint32_t index, Clock::time_point at) {
    {
      std::lock_guard lock(mu);
      log.emplace_back(index, at);
    }
    cv.notify_all();
  }
  void Clear() {
    std::lock_guard lock(mu);
    log.clear();
  }
  // When `index` arrived, waiting until `deadline`.
  std::optional<Clock::time_point> WaitFor(std::uint32_t index, Clock::time_point deadline) {
    std::unique_lock lock(mu);
    for (;;) {
      for (const auto& [i, at] : log) {
        if (i == index) return at;
      }
      if (cv.wait_until(lock, deadline) == std::cv_status::timeout) {
        for (const auto& [i, at] : log) {
          if (i == index) return at;
        }
        return std::nullopt;
      }
    }
  }
};

std::size_t CircularDistance(std::size_t a, std::size_t b, std::size_t n) {
  const std::size_t d = a > b ? a - b : b - a;
  return std::min(d, n - d);
}

// Times `call` `each` times after one uncounted call; a failed call is counted, not timed.
template <typename Call>
LatencyStats TimeCalls(int each, Call call) {
  (void)call();
  std::vector<double> ms;
  std::size_t failures = 0;
  std::string first;
  for (int i = 0; i < each; ++i) {
    const auto t0 = Clock::now();
    const Status status = call();
    const auto t1 = Clock::now();
    if (status.ok()) {
      ms.push_back(Millis(t1 - t0));
    } else {
      if (failures++ == 0) first = status.ToString();
    }
  }
  return Summarize(std::move(ms), failures, first);
}

}  // namespace

LatencyStats Summarize(std::vector<double> ms, std::size_t failures, std::string first_failure) {
  LatencyStats s;
  s.failures = failures;
  s.first_failure = std::move(first_failure);
  s.samples = ms.size();
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(ms.size())));
    return ms[std::clamp<std::size_t>(k, 1, ms.size()) - 1];
  };
  s.p50_ms = rank(0.50);
  s.p99_ms = rank(0.99);
  s.max_ms = ms.back();
  return s;
}

Result<LatencyStats> MeasureSeekLatency(std::uint16_t port, const StreamScenario& scene, const SeekOptions& options) {
  Arrivals arrivals;
  client::SceneClientOptions client_options;
  client_options.client_name = "ts_bench_server seek client";
  client_options.request_timeout = std::chrono::seconds(20);
  client_options.on_keyframe = [&arrivals](client::Keyframe k) { arrivals.Add(k.index, k.received); };
  auto connected = client::SceneClient::Connect("127.0.0.1", port, client_options);
  if (!connected.ok()) return connected.status();
  client::SceneClient& c = **connected;
  client::SceneSpec spec;
  spec.experiment = scene.experiment;
  spec.fields = {"temperature"};
  spec.nx = scene.nx;
  spec.ny = scene.ny;
  spec.nz = scene.nz;
  auto info = c.OpenScene(spec, 0);
  if (!info.ok()) return info.status();
  const std::vector<double>& times = info->keyframe_times_s;
  const std::size_t n = times.size();
  if (n < 4 * options.min_jump) return Status::InvalidArgument("too few keyframes to seek among");
  for (const auto& command : {client::PlaybackCommand::Loop(true), client::PlaybackCommand::RealTime()}) {
    auto state = c.Playback(info->scene_id, command);
    if (!state.ok()) return state.status();
  }

  std::mt19937 random(options.seed);
  // Not the last keyframe: with loop on, a clock at the record's end reads as its start, so its
  // bracketing pair is the first two keyframes and the last one is never sent for that seek.
  std::uniform_int_distribution<std::size_t> pick(0, n - 2);
  std::size_t previous = 0;
  std::vector<double> ms;
  std::size_t failures = 0;
  std::string first;
  for (int s = 0; s < options.seeks; ++s) {
    std::size_t target = pick(random);
    while (CircularDistance(target, previous, n) < options.min_jump) target = pick(random);
    previous = target;
    arrivals.Clear();
    const auto t0 = Clock::now();
    auto state = c.Playback(info->scene_id, client::PlaybackCommand::Seek(times[target]));
    if (!state.ok()) return state.status();
    const auto at = arrivals.WaitFor(static_cast<std::uint32_t>(target), t0 + options.timeout);
    if (at) {
      ms.push_back(Millis(*at - t0));
    } else if (failures++ == 0) {
      first = "keyframe " + std::to_string(target) + " did not arrive within " + std::to_string(options.timeout.count()) +
              " ms";
    }
  }
  return Summarize(std::move(ms), failures, first);
}

Result<QueryLatency> MeasureQueryLatency(std::uint16_t port, const std::string& experiment, int each,
                                         std::uint32_t seed) {
  auto connected = client::Client::Connect("127.0.0.1", port, std::chrono::seconds(20));
  if (!connected.ok()) return connected.status();
  client::Client& c = **connected;
  auto meta = c.GetMetadata(experiment);
  if (!meta.ok()) return meta.status();
  const auto [length, width, height] = meta->tunnel_size_m;
  const double t_lo = meta->start_time_s, t_hi = meta->end_time_s;
  std::mt19937 random(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };

  QueryLatency out;
  out.route_m = 100;
  out.speed_m_s = 1.2;
  const std::vector<std::string> six{"temperature", "optical_density", "o2", "co", "co2", "visibility"};
  out.probe_fields = six.size();
  out.probe_points = 100;
  out.probe = TimeCalls(each, [&] {
    client::ProbeRequest r;
    r.experiment = experiment;
    r.time_s = uniform(t_lo, t_hi);
    r.fields = six;
    for (std::size_t i = 0; i < out.probe_points; ++i) {
      r.points.push_back({uniform(0.01 * length, 0.99 * length), uniform(-0.49 * width, 0.49 * width),
                          uniform(0.01 * height, 0.99 * height)});
    }
    return c.Probe(r).status();
  });
  out.visibility = TimeCalls(each, [&] {
    client::VisibilityRequest r;
    r.experiment = experiment;
    r.time_s = uniform(t_lo, t_hi);
    r.from_m = {uniform(0.1 * length, 0.9 * length), 0, std::min(1.8, 0.5 * height)};
    r.direction = {uniform(0, 1) < 0.5 ? -1.0 : 1.0, 0, 0};
    r.fixed_step_m = 0;  // the exact integrator
    return c.Visibility(r).status();
  });
  const double walk_s = out.route_m / out.speed_m_s;
  out.dose = TimeCalls(each, [&] {
    client::DoseRequest r;
    r.experiment = experiment;
    const double x0 = uniform(0.02 * length, 0.98 * length - out.route_m);
    const double z = std::min(1.6, 0.5 * height);
    r.waypoints = {client::RouteWaypoint{{x0, 0, z}, std::nullopt}, client::RouteWaypoint{{x0 + out.route_m, 0, z}, std::nullopt}};
    r.speed_m_s = out.speed_m_s;
    r.start_time_s = uniform(t_lo, std::max(t_lo, t_hi - walk_s));
    auto result = c.Dose(r);
    if (result.ok()) out.dose_steps = result->steps.size();
    return result.status();
  });
  return out;
}

}  // namespace ts::bench
