#include "faulty_client_support.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <cstring>

#include "stream_support.h"

namespace ts::testing {

using namespace std::chrono_literals;

std::size_t RaiseOpenFileLimit(std::size_t want) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return 0;
  if (limit.rlim_cur < want) {
    limit.rlim_cur = std::min<rlim_t>(want, limit.rlim_max);
    (void)::setrlimit(RLIMIT_NOFILE, &limit);
    (void)::getrlimit(RLIMIT_NOFILE, &limit);
  }
  return static_cast<std::size_t>(limit.rlim_cur);
}

RssWatch::RssWatch(pid_t pid) {
  peak_ = ResidentBytes(pid);
  thread_ = std::thread([this, pid] {
    while (!stop_.load()) {
      const std::size_t now = ResidentBytes(pid);
      if (now > peak_.load()) peak_ = now;
      std::this_thread::sleep_for(10ms);
    }
  });
}

RssWatch::~RssWatch() { Stop(); }

void RssWatch::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

namespace {

// The temperatures of keyframe `index`, seeking there first.
Result<std::vector<float>> KeyframeAt(client::SceneClient& c, const client::SceneInfo& scene, std::uint32_t index) {
  auto sought = c.Playback(scene.scene_id, client::PlaybackCommand::Seek(scene.keyframe_times_s[index]));
  if (!sought.ok()) return sought.status();
  auto k = WaitForKeyframe(c, scene.scene_id, index, 10s);
  if (!k) return Status::Unavailable("keyframe " + std::to_string(index) + " did not arrive within 10 s");
  const client::KeyframeField* f = k->Field("temperature");
  if (f == nullptr) return Status::Internal("keyframe " + std::to_string(index) + " has no temperature");
  return f->values;
}

bool SameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

std::unique_ptr<WellBehavedClient> WellBehavedClient::Start(std::uint16_t port, std::string* error) {
  std::unique_ptr<WellBehavedClient> w(new WellBehavedClient());
  auto queries = client::Client::Connect("127.0.0.1", port);
  if (!queries.ok()) {
    *error = "client: " + queries.status().ToString();
    return nullptr;
  }
  w->queries_ = std::move(queries).value();
  w->scenes_ = ConnectScenes(port, error);
  if (!w->scenes_) return nullptr;
  w->probe_.experiment = kSample;
  w->probe_.time_s = 1200;
  w->probe_.points = {{100, 0, 4}, {600, 1, 6}, {616.65, 0, 7}, {800, -2, 3}};
  auto probe = w->queries_->Probe(w->probe_);
  if (!probe.ok()) {
    *error = "probe: " + probe.status().ToString();
    return nullptr;
  }
  w->probe_values_ = probe->fields.at(0).values;
  auto scene = w->scenes_->OpenScene(Section({"temperature"}, 616, 16, 16), 0);
  if (!scene.ok()) {
    *error = "scene: " + scene.status().ToString();
    return nullptr;
  }
  w->scene_ = *scene;
  for (std::uint32_t index : {10u, 40u, 70u}) {
    auto values = KeyframeAt(*w->scenes_, w->scene_, index);
    if (!values.ok()) {
      *error = values.status().ToString();
      return nullptr;
    }
    w->keyframes_[index] = std::move(values).value();
  }
  return w;
}

Status WellBehavedClient::Check(const std::string& when) {
  auto fail = [&](const std::string& what) { return Status::Internal(when + ": " + what); };
  auto list = queries_->ListExperiments();
  if (!list.ok()) return fail("list: " + list.status().ToString());
  if (list->size() != 1 || list->front().name != kSample) return fail("the list lost the sample");
  auto probe = queries_->Probe(probe_);
  if (!probe.ok()) return fail("probe: " + probe.status().ToString());
  if (probe->fields.at(0).values != probe_values_) return fail("the probe answers differently");
  for (const auto& [index, expected] : keyframes_) {
    auto values = KeyframeAt(*scenes_, scene_, index);
    if (!values.ok()) return fail(values.status().ToString());
    if (!SameFloats(*values, expected)) return fail("keyframe " + std::to_string(index) + " differs");
  }
  return Status::Ok();
}

Result<int> WellBehavedClient::ServerConnections() {
  auto status = queries_->GetServerStatus();
  if (!status.ok()) return status.status();
  if (!status->connections) return Status::Unavailable("the server does not count its connections");
  return *status->connections;
}

Result<int> WellBehavedClient::WaitForConnectionsAtMost(int at_most, std::chrono::milliseconds within) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (true) {
    auto n = ServerConnections();
    if (!n.ok() || *n <= at_most || std::chrono::steady_clock::now() >= deadline) return n;
    std::this_thread::sleep_for(50ms);
  }
}

std::string Mib(std::size_t bytes) { return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20)); }

}  // namespace ts::testing
