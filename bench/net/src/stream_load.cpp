#include "stream_load.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "light_client.h"
#include "ts/client/scene_client.h"

namespace ts::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kSetupTimeout = std::chrono::seconds(20);
constexpr auto kPollSlice = std::chrono::milliseconds(100);  // how often a waiting client checks for stop

// The keyframes of one window a client holds. Moving to another window keeps those held that lie
// in it, as the server's scheduler does (it does not send again what the client still holds).
class Window {
 public:
  Window(std::size_t keyframes, std::size_t size)
      : n_(keyframes), size_(std::min(size, keyframes)), in_(keyframes, 0), held_(keyframes, 0) {}

  void MoveTo(std::size_t start) {
    std::fill(in_.begin(), in_.end(), 0);
    for (std::size_t k = 0; k < size_; ++k) in_[(start + k) % n_] = 1;
    count_ = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      held_[i] = static_cast<char>(held_[i] && in_[i]);
      count_ += static_cast<std::size_t>(held_[i]);
    }
  }
  // Records `index` as held (also outside the window: it stays held until a move drops it).
  void Add(std::uint32_t index) {
    if (index >= n_ || held_[index]) return;
    held_[index] = 1;
    if (in_[index]) ++count_;
  }
  bool full() const { return count_ >= size_; }
  std::size_t size() const { return size_; }
  // "window at 576: held 60 of 64, missing 597 598 599 600" (at most 8 listed).
  std::string Describe(std::size_t start) const {
    std::string text = "window at " + std::to_string(start) + ": held " + std::to_string(count_) + " of " +
                       std::to_string(size_) + ", missing";
    int listed = 0;
    for (std::size_t k = 0; k < size_; ++k) {
      const std::size_t i = (start + k) % n_;
      if (held_[i]) continue;
      if (listed++ == 8) {
        text += " ...";
        break;
      }
      text += " " + std::to_string(i);
    }
    return text;
  }

 private:
  std::size_t n_, size_;
  std::vector<char> in_, held_;
  std::size_t count_ = 0;
};

v1::Envelope OpenSceneRequest(const StreamScenario& s, double time_s) {
  v1::Envelope e;
  auto* open = e.mutable_open_scene_request();
  auto* spec = open->mutable_spec();
  spec->set_experiment(s.experiment);
  spec->add_fields("temperature");
  spec->set_nx(s.nx);
  spec->set_ny(s.ny);
  spec->set_nz(s.nz);
  spec->set_encoding(v1::ENCODING_FLOAT32);
  open->set_time_s(time_s);
  open->set_lookahead_s(s.lookahead_s);
  return e;
}

v1::Envelope PlaybackRequest(std::uint32_t scene_id) {
  v1::Envelope e;
  e.mutable_playback_request()->set_scene_id(scene_id);
  return e;
}

client::SceneSpec SceneSpecOf(const StreamScenario& s) {
  client::SceneSpec spec;
  spec.experiment = s.experiment;
  spec.fields = {"temperature"};
  spec.nx = s.nx;
  spec.ny = s.ny;
  spec.nz = s.nz;
  spec.encoding = client::Encoding::kFloat32;
  return spec;
}

}  // namespace

ClientKindText Describe(ClientKind kind) {
  switch (kind) {
    case ClientKind::kSkim:
      return {"skim", "skim (reads keyframe heads)"};
    case ClientKind::kLight:
      return {"light", "light (parses, no decode)"};
    case ClientKind::kSceneClient:
      return {"SceneClient", "SceneClient (decodes)"};
  }
  return {"?", "?"};
}

struct StreamLoad::ClientState {
  std::atomic<std::uint64_t> keyframes{0}, windows{0}, timeouts{0};
  Status error;               // written by the client's thread only, read after it was joined
  std::string first_timeout;  // likewise: the first window it gave up on, described
  // The SceneClient's window, shared with its reader thread: declared before the client, so that
  // the client (and its reader thread) is gone before these are.
  std::mutex mu;
  std::condition_variable cv;
  std::optional<Window> window;
  std::vector<std::uint32_t> early;  // keyframes that came before the window was made
  // Set by the client's thread before it reports ready; read by Sample for the byte count.
  std::unique_ptr<LightClient> light;
  std::unique_ptr<client::SceneClient> scene;
};

namespace {

// Tells Start when every client is ready, or the first failure.
struct StartGate {
  std::mutex mu;
  std::condition_variable cv;
  int ready = 0;
  Status first_error;
  void Done(const Status& status) {
    std::lock_guard lock(mu);
    ++ready;
    if (!status.ok() && first_error.ok()) first_error = status;
    cv.notify_all();
  }
};

Status RunLight(LightClient::Framing framing, std::uint16_t port, const StreamScenario& s, std::size_t start_window,
                StreamLoad::ClientState& st, const std::atomic<bool>& stop, StartGate& gate) {
  auto connected = LightClient::Connect(port, kSetupTimeout, framing);
  if (!connected.ok()) return connected.status();
  st.light = std::move(connected).value();
  LightClient& c = *st.light;
  auto opened = c.Call(OpenSceneRequest(s, 0), nullptr, kSetupTimeout);
  if (!opened.ok()) return opened.status();
  const std::uint32_t scene_id = opened->open_scene_reply().scene_id();
  const auto& times = opened->open_scene_reply().keyframe_times_s();
  if (times.empty()) return Status::Unavailable("the scene has no keyframes");
  const std::size_t n = static_cast<std::size_t>(times.size());
  Window window(n, s.window);
  // What arrives while setting up is held too: the server will not send it again.
  auto on_push = [&](const v1::Envelope& m) {
    if (!m.has_keyframe()) return;
    ++st.keyframes;
    window.Add(m.keyframe().index());
  };
  for (int step = 0; step < 3; ++step) {
    v1::Envelope e = PlaybackRequest(scene_id);
    if (step == 0) e.mutable_playback_request()->set_speed(s.speed);
    if (step == 1) e.mutable_playback_request()->set_loop(true);
    if (step == 2) e.mutable_playback_request()->set_play(true);
    auto reply = c.Call(std::move(e), on_push, kSetupTimeout);
    if (!reply.ok()) return reply.status();
  }
  gate.Done(Status::Ok());

  std::size_t w = (start_window * window.size()) % n;
  while (!stop.load()) {
    window.MoveTo(w);
    v1::Envelope seek = PlaybackRequest(scene_id);
    seek.mutable_playback_request()->set_seek_s(times[static_cast<int>(w)]);
    auto sent = c.Send(std::move(seek));
    if (!sent.ok()) return sent.status();
    const auto deadline = Clock::now() + s.window_timeout;
    while (!window.full() && !stop.load() && Clock::now() < deadline) {
      auto message = c.Next(std::min(deadline, Clock::now() + kPollSlice));
      if (!message.ok()) return message.status();
      if (!message->has_value()) continue;
      const v1::Envelope& m = **message;
      if (m.has_keyframe()) {
        ++st.keyframes;
        window.Add(m.keyframe().index());
      } else if (m.has_error()) {
        return Status::Unavailable("the server answered with an error: " + m.error().message());
      }
    }
    if (window.full()) {
      ++st.windows;
    } else if (!stop.load()) {
      if (st.timeouts++ == 0) st.first_timeout = window.Describe(w);
    }
    w = (w + window.size()) % n;
  }
  return Status::Ok();
}

Status RunSceneClient(std::uint16_t port, const StreamScenario& s, std::size_t start_window,
                      StreamLoad::ClientState& st, const std::atomic<bool>& stop, StartGate& gate) {
  client::SceneClientOptions options;
  options.client_name = "ts_bench_server scene client";
  options.request_timeout = kSetupTimeout;
  options.on_keyframe = [&st](client::Keyframe k) {
    ++st.keyframes;
    std::lock_guard lock(st.mu);
    if (!st.window) {
      st.early.push_back(k.index);  // before the scene's size is known: held all the same
      return;
    }
    st.window->Add(k.index);
    if (st.window->full()) st.cv.notify_all();
  };
  auto connected = client::SceneClient::Connect("127.0.0.1", port, options);
  if (!connected.ok()) return connected.status();
  st.scene = std::move(connected).value();
  client::SceneClient& c = *st.scene;
  auto info = c.OpenScene(SceneSpecOf(s), 0, "", s.lookahead_s);
  if (!info.ok()) return info.status();
  const std::vector<double>& times = info->keyframe_times_s;
  if (times.empty()) return Status::Unavailable("the scene has no keyframes");
  for (const auto& command : {client::PlaybackCommand::Speed(s.speed), client::PlaybackCommand::Loop(true),
                              client::PlaybackCommand::Play()}) {
    auto state = c.Playback(info->scene_id, command);
    if (!state.ok()) return state.status();
  }
  const std::size_t n = times.size();
  {
    std::lock_guard lock(st.mu);
    st.window.emplace(n, s.window);
    for (std::uint32_t index : st.early) st.window->Add(index);
  }
  gate.Done(Status::Ok());

  std::size_t w = (start_window * std::min(s.window, n)) % n;
  while (!stop.load()) {
    {
      std::lock_guard lock(st.mu);
      st.window->MoveTo(w);
    }
    auto state = c.Playback(info->scene_id, client::PlaybackCommand::Seek(times[w]));
    if (!state.ok()) return state.status();
    const auto deadline = Clock::now() + s.window_timeout;
    bool full = false;
    std::string described;
    {
      std::unique_lock lock(st.mu);
      while (!(full = st.window->full()) && !stop.load() && Clock::now() < deadline) {
        st.cv.wait_until(lock, std::min(deadline, Clock::now() + kPollSlice));
      }
      if (!full && st.timeouts.load() == 0) described = st.window->Describe(w);
    }
    if (full) {
      ++st.windows;
    } else if (!stop.load()) {
      if (st.timeouts++ == 0) st.first_timeout = described;
    }
    w = (w + std::min(s.window, n)) % n;
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<StreamLoad>> StreamLoad::Start(ClientKind kind, std::uint16_t port,
                                                      const StreamScenario& scenario, int clients) {
  std::unique_ptr<StreamLoad> load(new StreamLoad());
  auto gate = std::make_shared<StartGate>();
  for (int i = 0; i < clients; ++i) {
    load->clients_.push_back(std::make_unique<ClientState>());
  }
  for (int i = 0; i < clients; ++i) {
    ClientState& st = *load->clients_[static_cast<std::size_t>(i)];
    load->threads_.emplace_back([&st, gate, kind, port, scenario, i, stop = &load->stop_] {
      Status status;
      // Threads the client library starts from this one inherit its nice value.
      if (scenario.nice) (void)setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 19);
      try {
        const auto start_window = static_cast<std::size_t>(i);
        switch (kind) {
          case ClientKind::kSkim:
            status = RunLight(LightClient::Framing::kSkim, port, scenario, start_window, st, *stop, *gate);
            break;
          case ClientKind::kLight:
            status = RunLight(LightClient::Framing::kParse, port, scenario, start_window, st, *stop, *gate);
            break;
          case ClientKind::kSceneClient:
            status = RunSceneClient(port, scenario, start_window, st, *stop, *gate);
            break;
        }
      } catch (const std::exception& e) {
        status = Status::Internal(std::string("client thread: ") + e.what());
      }
      st.error = status;
      // A client that failed before it was ready still counts at the gate, with its error.
      if (!status.ok()) gate->Done(status);
    });
  }
  std::unique_lock lock(gate->mu);
  gate->cv.wait(lock, [&] { return gate->ready >= clients || !gate->first_error.ok(); });
  const Status first = gate->first_error;
  lock.unlock();
  if (!first.ok()) {
    (void)load->Stop();
    return first;
  }
  return load;
}

StreamLoad::~StreamLoad() { (void)Stop(); }

LoadSnapshot StreamLoad::Sample() const {
  LoadSnapshot s;
  for (const auto& c : clients_) {
    if (c->light) s.bytes += c->light->bytes_received();
    if (c->scene) s.bytes += c->scene->bytes_received();
    s.keyframes += c->keyframes.load();
    s.windows += c->windows.load();
    s.timeouts += c->timeouts.load();
  }
  return s;
}

std::vector<std::string> StreamLoad::TimeoutExamples(std::size_t at_most) const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < clients_.size() && out.size() < at_most; ++i) {
    if (!clients_[i]->first_timeout.empty()) out.push_back("client " + std::to_string(i) + ", " + clients_[i]->first_timeout);
  }
  return out;
}

Status StreamLoad::Stop() {
  if (stopped_) return Status::Ok();
  stopped_ = true;
  stop_.store(true);
  for (auto& t : threads_) t.join();
  for (const auto& c : clients_) {
    if (!c->error.ok()) return c->error;
  }
  return Status::Ok();
}

Result<WarmPass> WarmFrameCache(std::uint16_t port, const StreamScenario& scenario) {
  const auto start = Clock::now();
  auto connected = LightClient::Connect(port, kSetupTimeout);
  if (!connected.ok()) return connected.status();
  LightClient& c = **connected;
  WarmPass pass;
  std::vector<char> seen;
  std::optional<Window> window;
  // Also while setting up: what arrives then is held, and the server will not send it again.
  auto on_keyframe = [&](const v1::Envelope& m) {
    if (!m.has_keyframe()) return;
    pass.max_frame_bytes = std::max(pass.max_frame_bytes, proto::kFrameHeaderBytes + m.ByteSizeLong());
    const std::uint32_t index = m.keyframe().index();
    if (window) window->Add(index);
    if (index < seen.size() && !seen[index]) {
      seen[index] = 1;
      ++pass.keyframes_seen;
    }
  };
  auto opened = c.Call(OpenSceneRequest(scenario, 0), nullptr, kSetupTimeout);
  if (!opened.ok()) return opened.status();
  const std::uint32_t scene_id = opened->open_scene_reply().scene_id();
  const auto& times = opened->open_scene_reply().keyframe_times_s();
  pass.keyframes_total = static_cast<std::size_t>(times.size());
  if (times.empty()) return Status::Unavailable("the scene has no keyframes");
  seen.assign(pass.keyframes_total, 0);
  window.emplace(pass.keyframes_total, scenario.window);
  for (int step = 0; step < 3; ++step) {
    v1::Envelope e = PlaybackRequest(scene_id);
    if (step == 0) e.mutable_playback_request()->set_speed(scenario.speed);
    if (step == 1) e.mutable_playback_request()->set_loop(true);
    if (step == 2) e.mutable_playback_request()->set_play(true);
    auto reply = c.Call(std::move(e), on_keyframe, kSetupTimeout);
    if (!reply.ok()) return reply.status();
  }
  for (std::size_t w = 0; w < pass.keyframes_total; w += window->size()) {
    window->MoveTo(w);
    v1::Envelope seek = PlaybackRequest(scene_id);
    seek.mutable_playback_request()->set_seek_s(times[static_cast<int>(w)]);
    auto sent = c.Send(std::move(seek));
    if (!sent.ok()) return sent.status();
    const auto deadline = Clock::now() + scenario.window_timeout;
    while (!window->full() && Clock::now() < deadline) {
      auto message = c.Next(deadline);
      if (!message.ok()) return message.status();
      if (!message->has_value()) break;
      if ((*message)->has_error()) {
        return Status::Unavailable("the server answered with an error: " + (*message)->error().message());
      }
      on_keyframe(**message);
    }
    if (!window->full() && pass.windows_timed_out++ == 0) pass.first_timeout = window->Describe(w);
  }
  pass.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return pass;
}

Result<v1::ServerStatusReply> QueryServerStatus(std::uint16_t port) {
  auto connected = LightClient::Connect(port, kSetupTimeout);
  if (!connected.ok()) return connected.status();
  v1::Envelope request;
  request.mutable_server_status_request();
  auto reply = (*connected)->Call(std::move(request), nullptr, kSetupTimeout);
  if (!reply.ok()) return reply.status();
  if (!reply->has_server_status_reply()) return Status::Unavailable("no ServerStatusReply");
  return reply->server_status_reply();
}

}  // namespace ts::bench
