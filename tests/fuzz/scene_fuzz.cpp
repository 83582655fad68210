// Fuzzes the scene and shared-session requests of server/stream (OpenScene, UpdateScene,
// CloseScene, Playback, JoinSession, LeaveSession, SetCamera, HandOver, SetFollow, ClockSync) on a
// real, wired ts::server::Server (loopback TCP, its worker pools and ticker, a real SQLite file
// holding the sample memorial-615b), driven by two client connections so that shared sessions
// have a second member. Structure-aware: every record of the input becomes one valid Envelope of
// one of those kinds, whose body is the record's bytes parsed as that request message.
//
// Input: byte 0 picks each connection's Hello token (bits 0-1 connection A, bits 2-3 B: 0 none,
// 1 read, 2 write, 3 admin; the server requires a token to read). Then records, at most
// kMaxRecords: [selector][length, 2 bytes little-endian][payload]. Selector bit 0: the connection;
// selector >> 1 (mod 11): the kind, in the order above, then "wait" (let keyframes and ticks flow
// for payload[0] % 16 ms, kMaxWaitMs per input at most). A payload that does not parse as its
// message is skipped.
//
// Checks beyond "no crash": every request gets its reply, with its id, within kReplyWait; the reply
// is the request's kind or an ErrorReply, never INTERNAL or UNSPECIFIED; everything the server
// sends is well framed; every keyframe names a scene the connection opened, an index and time of
// that scene's keyframe times, a spec version it was told of, and fills that version's grid; once
// both connections are closed, the server holds no scene and no session.
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fuzz_support.h"
#include "ts/auth/access.h"
#include "ts/import/bundle.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"
#include "ts/server/server.h"
#include "ts/store/experiment_store.h"

namespace {

namespace v1 = ::tunnelsight::v1;
using Clock = std::chrono::steady_clock;
using ts::fuzz::Require;

constexpr std::size_t kMaxRecords = 24;
constexpr int kMaxWaitMs = 24;  // all "wait" records of one input together
// Long: three sanitized fuzzers on two cores starve the server's threads for seconds at a time (a
// reply 10 s late was seen so); a hung server still fails, and the input timeout (run-fuzz) is 90 s.
constexpr auto kReplyWait = std::chrono::seconds(30);
constexpr const char* kTokens[] = {"", "fuzz-read-token-0000001", "fuzz-write-token-000001", "fuzz-admin-token-000001"};

// TS_FUZZ_SERVER_LOG: the server's request log (a line per answered request) and what the client
// sends, appended there, to tell a request that was never answered from a reply that never arrived.
std::FILE* TraceFile() {
  static std::FILE* file = [] {
    const char* name = std::getenv("TS_FUZZ_SERVER_LOG");
    return name != nullptr && *name != 0 ? std::fopen(name, "a") : nullptr;
  }();
  return file;
}
bool Tracing() { return TraceFile() != nullptr; }
void Trace(const std::string& line) {
  static std::mutex mu;
  if (!Tracing()) return;
  std::lock_guard lock(mu);
  std::fprintf(TraceFile(), "%s\n", line.c_str());
  std::fflush(TraceFile());
}

struct World {
  std::unique_ptr<ts::server::Server> server;

  World() {
    auto bundle = ts::import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / "memorial-615b");
    Require(bundle.ok(), "the sample does not read: " + bundle.status().ToString());
    const auto db = ts::fuzz::ScratchDir() / "scene.db";
    {
      auto store = ts::store::ExperimentStore::Open(db);
      Require(store.ok(), "the store does not open: " + store.status().ToString());
      Require((*store)->Import(*bundle).ok(), "the sample does not import");
    }
    auto tokens = ts::auth::TokenTable::Parse(
        "fuzz-read-token-0000001 read\nfuzz-write-token-000001 write\nfuzz-admin-token-000001 admin\n", "fuzz");
    Require(tokens.ok(), "the fuzz token table does not parse");
    auto policy = std::make_shared<ts::auth::AccessPolicy>();
    policy->tokens = std::move(tokens).value();
    policy->require_read_token = true;

    ts::server::ServerConfig config;
    config.db_file = db;
    config.port = 0;
    config.worker_threads = 2;
    config.io_threads = 1;
    config.session.authenticate = [policy](std::string_view token) { return policy->Authenticate(token); };
    // Small grids keep a keyframe to milliseconds under the sanitizers, and a short lookahead the
    // keyframes a playing scene computes ahead; the checks are the same code at any limit.
    config.stream.limits.max_points = 512;
    config.stream.max_lookahead_s = 4;
    config.stream.frame_cache_bytes = std::size_t{16} << 20;
    if (Tracing()) config.session.log = [](const std::string& line) { Trace(line); };
    auto started = ts::server::Server::Start(std::move(config));
    Require(started.ok(), "the server does not start: " + started.status().ToString());
    server = std::move(started).value();
  }
};

World& TheWorld() {
  static World* world = new World;  // never destroyed: its threads may still run at exit
  return *world;
}

// What a connection was told of one scene.
struct SceneView {
  std::vector<double> times;
  std::map<std::uint64_t, v1::Grid> grids;  // by spec version
};

// A blocking client connection speaking the framing by hand (the fuzzer sends what no real client
// would), with a deadline on every wait.
class Connection {
 public:
  explicit Connection(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    Require(fd_ >= 0, "no socket");
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    Require(::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0, "cannot connect");
    const int one = 1;  // each request is one small write: never held back waiting for an ACK
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~Connection() { ::close(fd_); }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void Send(const v1::Envelope& e) {
    if (Tracing()) {
      sockaddr_in local{};
      socklen_t len = sizeof local;
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
      Trace("client port " + std::to_string(ntohs(local.sin_port)) + " sends " + std::to_string(e.request_id()) + " " +
            std::string(ts::proto::KindName(e)));
    }
    auto frame = ts::proto::EncodeFrame(e);
    Require(frame.ok(), "a request does not frame");
    // The server may have closed (a refused Hello): a failed send shows as a missing reply.
    std::size_t at = 0;
    while (at < frame->size()) {
      const ssize_t n = ::send(fd_, frame->data() + at, frame->size() - at, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;
      at += static_cast<std::size_t>(n);
    }
  }

  // The next message, waiting until `deadline`; nullopt at the deadline or when the server closed.
  std::optional<v1::Envelope> Receive(Clock::time_point deadline) {
    for (;;) {
      if (auto m = decoder_.Next()) return m;
      Require(!decoder_.failed(), "the server sent a malformed frame: " + decoder_.status().ToString());
      if (eof_) return std::nullopt;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      pollfd p{fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left)));
      // libFuzzer's timeout alarm (SIGALRM) interrupts whichever thread it lands on: a wait cut
      // short by it goes on waiting, rather than reporting a reply that never came.
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) return std::nullopt;
      std::array<char, 1 << 16> buffer;
      const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        eof_ = true;
        continue;
      }
      (void)decoder_.Feed(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
    }
  }

  void CloseSend() { ::shutdown(fd_, SHUT_WR); }
  bool eof() const { return eof_; }

  std::map<std::uint32_t, SceneView> scenes;  // every scene opened on it, closed ones too
  std::vector<v1::Keyframe> unchecked;        // keyframes awaiting the reply of the request in flight

 private:
  int fd_;
  ts::proto::FrameDecoder decoder_;
  bool eof_ = false;
};

std::size_t BytesPerValue(v1::Encoding e) {
  if (e == v1::ENCODING_QUANT16) return 2;
  if (e == v1::ENCODING_QUANT8) return 1;
  return 4;
}

void CheckKeyframe(const Connection& c, const v1::Keyframe& k) {
  auto scene = c.scenes.find(k.scene_id());
  Require(scene != c.scenes.end(), "a keyframe for scene " + std::to_string(k.scene_id()) + ", never opened here");
  const SceneView& view = scene->second;
  Require(k.index() < view.times.size() && view.times[k.index()] == k.time_s(),
          "a keyframe's index and time are not one of its scene's keyframe times");
  auto grid = view.grids.find(k.spec_version());
  Require(grid != view.grids.end(), "a keyframe of a spec version the client was never told of");
  Require(grid->second.SerializeAsString() == k.grid().SerializeAsString(), "a keyframe's grid is not its spec's");
  const std::size_t points = static_cast<std::size_t>(k.grid().nx()) * static_cast<std::size_t>(k.grid().ny()) *
                             static_cast<std::size_t>(k.grid().nz());
  Require(k.fields_size() > 0, "a keyframe without fields");
  for (const auto& f : k.fields()) {
    Require(f.values().size() == points * BytesPerValue(f.encoding()), "a keyframe field does not fill the grid");
  }
}

// A push: keyframes are kept until the request in flight is answered (a keyframe may overtake the
// reply that tells of its scene); session states need nothing more than to parse.
void TakePush(Connection& c, v1::Envelope m) {
  Require(m.request_id() == 0, "an answer to no request in flight");
  Require(m.has_keyframe() || m.has_session_state(), "a push that is neither a keyframe nor a session state");
  if (m.has_keyframe()) c.unchecked.push_back(std::move(*m.mutable_keyframe()));
}

void CheckPending(Connection& c) {
  for (const auto& k : c.unchecked) CheckKeyframe(c, k);
  c.unchecked.clear();
}

// Whatever `c` has been sent by now.
void Drain(Connection& c, Clock::duration for_at_least = {}) {
  const auto until = Clock::now() + for_at_least;
  while (auto m = c.Receive(until)) TakePush(c, std::move(*m));
  CheckPending(c);
}

// Wires `reply`'s news into what `c` knows, and checks it answers `request`.
void TakeReply(Connection& c, const v1::Envelope& request, const v1::Envelope& reply) {
  const std::string kind(ts::proto::KindName(request));
  Require(reply.request_id() == request.request_id(), "the reply to " + kind + " has another id");
  if (reply.has_error()) {
    const auto code = reply.error().code();
    Require(code != v1::ERROR_CODE_INTERNAL && code != v1::ERROR_CODE_UNSPECIFIED,
            "the server failed on " + kind + ": " + reply.error().message());
    return;
  }
  // The reply's body field number is its request's plus one (proto/tunnelsight.proto).
  Require(static_cast<int>(reply.body_case()) == static_cast<int>(request.body_case()) + 1,
          "the reply to " + kind + " is a " + std::string(ts::proto::KindName(reply)));
  if (reply.has_open_scene_reply()) {
    const auto& r = reply.open_scene_reply();
    Require(r.scene_id() >= 1 && c.scenes.count(r.scene_id()) == 0, "OpenScene gave a scene id already used");
    Require(r.spec_version() == 1, "a scene opens at spec version 1");
    SceneView& view = c.scenes[r.scene_id()];
    view.times.assign(r.keyframe_times_s().begin(), r.keyframe_times_s().end());
    Require(std::is_sorted(view.times.begin(), view.times.end()) &&
                std::adjacent_find(view.times.begin(), view.times.end()) == view.times.end(),
            "keyframe times are not sorted and distinct");
    view.grids[1] = r.grid();
  } else if (reply.has_update_scene_reply()) {
    auto scene = c.scenes.find(request.update_scene_request().scene_id());
    Require(scene != c.scenes.end(), "UpdateScene succeeded on a scene never opened here");
    const auto& grids = scene->second.grids;
    Require(reply.update_scene_reply().spec_version() > grids.rbegin()->first, "UpdateScene did not raise the version");
    scene->second.grids[reply.update_scene_reply().spec_version()] = reply.update_scene_reply().grid();
  }
}

// Sends `request` on `c` and waits for its reply, checking the pushes that come before it.
void Exchange(Connection& c, const v1::Envelope& request) {
  c.Send(request);
  const auto sent = Clock::now();
  const auto deadline = sent + kReplyWait;
  for (;;) {
    auto m = c.Receive(deadline);
    if (!m) {
      // A connection refused at its Hello is closed by the server: nothing more is answered.
      if (c.eof()) return;
      const std::string what = "no reply to " + std::string(ts::proto::KindName(request)) + " after " +
                               std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - sent).count()) +
                               " ms";
      ts::fuzz::DumpThreadsIfAsked(what);
      Require(false, what);
    }
    if (m->request_id() != request.request_id()) {
      TakePush(c, std::move(*m));
      continue;
    }
    TakeReply(c, request, *m);
    CheckPending(c);
    return;
  }
}

// Sets the body of `e` to the request of kind `kind` parsed from `payload`; false when it does not
// parse, or for the "wait" kind.
bool MakeRequest(int kind, std::string_view payload, v1::Envelope& e) {
  const auto parse = [&](google::protobuf::Message* m) {
    return m->ParseFromArray(payload.data(), static_cast<int>(payload.size()));
  };
  switch (kind) {
    case 0: return parse(e.mutable_open_scene_request());
    case 1: return parse(e.mutable_update_scene_request());
    case 2: return parse(e.mutable_close_scene_request());
    case 3: return parse(e.mutable_playback_request());
    case 4: return parse(e.mutable_join_session_request());
    case 5: return parse(e.mutable_leave_session_request());
    case 6: return parse(e.mutable_set_camera_request());
    case 7: return parse(e.mutable_hand_over_request());
    case 8: return parse(e.mutable_set_follow_request());
    case 9: return parse(e.mutable_clock_sync_request());
    default: return false;
  }
}
constexpr int kKinds = 11;  // the ten requests and "wait"

void Greet(Connection& c, const char* token) {
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(1);
  hello.mutable_hello()->set_token(token);
  c.Send(hello);
  const auto asked = Clock::now();
  auto reply = c.Receive(asked + kReplyWait);
  const auto ms = std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - asked).count());
  if (!reply && !c.eof()) ts::fuzz::DumpThreadsIfAsked("no answer to a Hello");
  Require(reply.has_value(), "no answer to a Hello (" + std::string(c.eof() ? "closed" : "silent") + " after " + ms +
                                 " ms)");
  Require(reply->has_hello_reply(), "a Hello answered by " + std::string(ts::proto::KindName(*reply)) + ": " +
                                        reply->error().message());
}

// Waits until the server has let go of every scene and session of closed connections.
void RequireServerIdle(std::uint16_t port) {
  Connection status(port);
  Greet(status, kTokens[1]);
  const auto deadline = Clock::now() + kReplyWait;
  for (std::uint64_t id = 2;; ++id) {
    v1::Envelope request;
    request.set_request_id(id);
    request.mutable_server_status_request();
    status.Send(request);
    auto reply = status.Receive(deadline);
    Require(reply && reply->has_server_status_reply(), "the server does not answer ServerStatus");
    const auto& s = reply->server_status_reply();
    if (s.scenes() == 0 && s.sessions() == 0) return;
    Require(Clock::now() < deadline, "scenes or sessions are left 30 s after their connections closed");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  World& w = TheWorld();
  Trace("--- input of " + std::to_string(size) + " bytes");
  const std::uint16_t port = w.server->port();
  std::array<std::unique_ptr<Connection>, 2> conns;
  for (int i = 0; i < 2; ++i) {
    conns[i] = std::make_unique<Connection>(port);
    Greet(*conns[i], kTokens[(data[0] >> (2 * i)) & 3]);
  }
  std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::uint64_t next_id = 2;
  int waited_ms_left = kMaxWaitMs;
  for (std::size_t r = 0; r < kMaxRecords && rest.size() >= 3; ++r) {
    const auto selector = static_cast<std::uint8_t>(rest[0]);
    const std::size_t length =
        static_cast<std::size_t>(static_cast<std::uint8_t>(rest[1])) | static_cast<std::size_t>(static_cast<std::uint8_t>(rest[2])) << 8;
    rest.remove_prefix(3);
    const std::string_view payload = rest.substr(0, length);
    rest.remove_prefix(payload.size());
    Connection& c = *conns[selector & 1];
    const int kind = (selector >> 1) % kKinds;
    if (kind == kKinds - 1) {
      const int ms = std::min(waited_ms_left, payload.empty() ? 0 : static_cast<std::uint8_t>(payload[0]) % 16);
      waited_ms_left -= ms;
      Drain(c, std::chrono::milliseconds(ms));
      continue;
    }
    v1::Envelope request;
    request.set_request_id(next_id++);
    if (!MakeRequest(kind, payload, request)) continue;
    Exchange(c, request);
    Drain(*conns[1 - (selector & 1)]);
  }
  for (auto& c : conns) {
    // Until the server closes its side too: every push is checked.
    c->CloseSend();
    const auto deadline = Clock::now() + kReplyWait;
    while (auto m = c->Receive(deadline)) TakePush(*c, std::move(*m));
    Require(c->eof(), "the server does not close a connection within 30 s of its client closing");
    CheckPending(*c);
  }
  conns = {};
  RequireServerIdle(port);
  return 0;
}
