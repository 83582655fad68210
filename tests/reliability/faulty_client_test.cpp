// Faulty clients against the real tunnelsight-server (a child process, so that the memory measured
// is the server's own): one that disconnects mid-stream, ones that never read while streaming, ones
// that send their Hello a byte at a time (slowloris), a thousand connections at once, handshakes
// with wrong protocol versions, and scenes asking for a billion cells. In each, a well-behaved
// client gets the same answers and keyframes as before the fault, meanwhile and afterwards, and the
// server's resident memory (VmRSS, sampled every 10 ms) stays under a stated bound; the figures
// are printed. The session rules themselves (one wrong version, one silent client, one slow reader,
// malformed frames) are tested in tests/integration/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <thread>

#include "faulty_client_support.h"
#include "stream_support.h"
#include "test_support.h"
#include "ts/proto/envelope.h"
#include "ts/testing/child_process.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr int kThousand = 1000;

v1::Envelope OpenVolume(std::uint64_t id, int nx, int ny, int nz) { return OpenRequest(id, WireVolume(nx, ny, nz), 0); }

// A PlaybackRequest for `scene` whose action `act` sets.
v1::Envelope Playback(std::uint64_t id, std::uint32_t scene, void (*act)(v1::PlaybackRequest&)) {
  v1::Envelope e;
  e.set_request_id(id);
  e.mutable_playback_request()->set_scene_id(scene);
  act(*e.mutable_playback_request());
  return e;
}

// A raw connection that said Hello and opened a whole-tunnel scene (200 x 20 x 20 float32 points,
// 320 kB a keyframe) playing at 16x, looping; nullptr when the server refused any of it.
std::unique_ptr<RawConnection> StreamingRaw(std::uint16_t port) {
  auto c = std::make_unique<RawConnection>(port, 10s);
  if (!c->connected() || !c->Greet()) return nullptr;
  if (!c->Send(OpenVolume(2, 200, 20, 20)) ||
      !c->Send(Playback(3, 1, [](v1::PlaybackRequest& r) { r.set_loop(true); })) ||
      !c->Send(Playback(4, 1, [](v1::PlaybackRequest& r) { r.set_speed(16); })) ||
      !c->Send(Playback(5, 1, [](v1::PlaybackRequest& r) { r.set_play(true); }))) {
    return nullptr;
  }
  return c;
}

class FaultyClientTest : public ::testing::Test {
 public:
  void SetUp() override {
    // Before the server starts, which inherits the limit: a thousand sockets on each side.
    file_limit_ = RaiseOpenFileLimit(kThousand + 200);
    const auto db = dir_.path() / "experiments.db";
    ASSERT_TRUE(MakeSampleDatabase(db).ok());
    auto server = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir_.path() / "stderr.txt");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::move(server).value();
    std::string error;
    good_ = WellBehavedClient::Start(server_.port, &error);
    ASSERT_NE(good_, nullptr) << error;
    baseline_ = Rss();
    ASSERT_GT(baseline_, 0u);
  }

  std::size_t Rss() const { return ResidentBytes(server_.process->pid()); }
  pid_t pid() const { return server_.process->pid(); }
  std::uint16_t port() const { return server_.port; }
  void ExpectServed(const std::string& when) {
    const Status s = good_->Check(when);
    EXPECT_TRUE(s.ok()) << s.ToString();
  }
  // The well-behaved client's two connections are all that is left, within 10 s.
  void ExpectOnlyTheGoodClientLeft() {
    auto n = good_->WaitForConnectionsAtMost(2, 10s);
    ASSERT_TRUE(n.ok()) << n.status().ToString();
    EXPECT_LE(*n, 2) << "connections the server still holds";
  }
  void Report(const char* fault, std::size_t peak, std::size_t after) const {
    std::printf("[faulty] %s: server RSS %s before, peak %s, %s after\n", fault, Mib(baseline_).c_str(),
                Mib(peak).c_str(), Mib(after).c_str());
  }

  TempDir dir_{"faulty"};
  std::size_t file_limit_ = 0;
  ServerChild server_;
  std::unique_ptr<WellBehavedClient> good_;
  std::size_t baseline_ = 0;
};

TEST_F(FaultyClientTest, ClientsThatDisconnectMidStreamLeaveNothingBehind) {
  RssWatch watch(pid());
  for (int i = 0; i < 10; ++i) {
    // Keyframes pile up unread, then the socket closes: a reset in the middle of the server's writes.
    auto raw = StreamingRaw(port());
    ASSERT_NE(raw, nullptr);
    std::this_thread::sleep_for(100ms);
    raw.reset();
    // The real client library, dropped between two keyframes of a playing scene.
    std::string error;
    auto scenes = ConnectScenes(port(), &error);
    ASSERT_NE(scenes, nullptr) << error;
    auto info = scenes->OpenScene(Volume({"temperature"}, 200, 20, 20), 0);
    ASSERT_TRUE(info.ok()) << info.status().ToString();
    ASSERT_TRUE(scenes->Playback(info->scene_id, client::PlaybackCommand::Speed(16)).ok());
    ASSERT_TRUE(scenes->Playback(info->scene_id, client::PlaybackCommand::Play()).ok());
    ASSERT_EQ(KeyframesUntil(
                  *scenes, info->scene_id, [](const auto& ks) { return ks.size() >= 2; }, 10s)
                  .size(),
              2u);
    scenes.reset();
    if (i % 3 == 0) ExpectServed("after disconnect " + std::to_string(i));
  }
  ExpectOnlyTheGoodClientLeft();
  ExpectServed("after 20 disconnects");
  watch.Stop();
  const std::size_t after = Rss();
  Report("20 mid-stream disconnects", watch.peak(), after);
  EXPECT_LT(watch.peak(), baseline_ + 64 * kMiB);
  EXPECT_LT(after, baseline_ + 32 * kMiB);
}

TEST_F(FaultyClientTest, ClientsThatNeverReadWhileStreamingHoldOnlyTheirQueues) {
  // Whole-tunnel scenes of 1.6 MB keyframes, sought back and forth every 100 ms: each seek pushes a
  // new keyframe pair, far more than the sockets' buffers hold, and none of it is ever read.
  constexpr int kStuck = 8, kSeeks = 30;
  constexpr std::size_t kFrameBytes = std::size_t{250} * 40 * 40 * 4;
  RssWatch watch(pid());
  std::vector<std::unique_ptr<RawConnection>> stuck;
  for (int i = 0; i < kStuck; ++i) {
    stuck.push_back(std::make_unique<RawConnection>(port(), 10s));
    ASSERT_TRUE(stuck.back()->Greet());
    ASSERT_TRUE(stuck.back()->Send(OpenVolume(2, 250, 40, 40)));
  }
  for (int seek = 0; seek < kSeeks; ++seek) {
    for (auto& c : stuck) ASSERT_TRUE(c->Send(SeekRequest(10 + seek, 1, seek % 2 ? 0 : 2400)));
    if (seek % 10 == 5)
      ExpectServed("while " + std::to_string(kStuck) + " clients never read, seek " + std::to_string(seek));
    std::this_thread::sleep_for(100ms);
  }
  std::this_thread::sleep_for(1s);
  const std::size_t stuck_rss = Rss();
  ExpectServed("while the stuck clients are still connected");
  stuck.clear();
  ExpectOnlyTheGoodClientLeft();
  ExpectServed("after the stuck clients left");
  watch.Stop();
  std::printf(
      "[faulty] %d never-reading clients, %d seeks each of 1.6 MB keyframes: server RSS %s while stuck "
      "(%s if every push were queued)\n",
      kStuck, kSeeks, Mib(stuck_rss).c_str(), Mib(baseline_ + kStuck * kSeeks * 2 * kFrameBytes).c_str());
  Report("never-reading clients", watch.peak(), Rss());
  // Each stuck connection holds at most the keyframe being written and one replaceable push (plus
  // what its socket buffers took); plus the shared frame cache's entries and one being composed.
  EXPECT_LT(watch.peak(), baseline_ + kStuck * 4 * kFrameBytes + 48 * kMiB);
}

TEST_F(FaultyClientTest, ASlowlorisHelloIsClosedByTheHandshakeTimeout) {
  constexpr int kSlow = 20;
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
  hello.mutable_hello()->set_client_name("slowloris-slowloris-slowloris");
  auto frame = proto::EncodeFrame(hello);
  ASSERT_TRUE(frame.ok());
  // Paced so that the whole Hello would take 8 s, well past the server's 5 s handshake timeout.
  const auto every = std::chrono::milliseconds(8000 / frame->size());
  struct Slow {
    std::unique_ptr<RawConnection> c;
    std::size_t sent = 0;
    std::optional<v1::Envelope> reply;
    Clock::duration closed_after{};
  };
  RssWatch watch(pid());
  const auto start = Clock::now();
  std::vector<Slow> slow(kSlow);
  for (auto& s : slow) {
    s.c = std::make_unique<RawConnection>(port(), 1ms);
    ASSERT_TRUE(s.c->connected());
  }
  int open = kSlow;
  for (int round = 0; open > 0 && Clock::now() - start < 15s; ++round) {
    for (auto& s : slow) {
      if (s.reply) continue;
      if (s.sent < frame->size() && s.c->SendBytes(frame->substr(s.sent, 1))) ++s.sent;
      if ((s.reply = s.c->Receive())) {
        s.closed_after = Clock::now() - start;
        --open;
      }
    }
    if (round % 25 == 10) ExpectServed("while " + std::to_string(open) + " slowloris clients trickle");
    std::this_thread::sleep_for(every);
  }
  for (auto& s : slow) {
    ASSERT_TRUE(s.reply.has_value()) << "a slowloris connection got no reply in 15 s";
    ASSERT_TRUE(s.reply->has_error());
    EXPECT_NE(s.reply->error().message().find("no hello within 5"), std::string::npos) << s.reply->error().message();
    EXPECT_LT(s.sent, frame->size());
    EXPECT_GE(s.closed_after, 4500ms);
    EXPECT_LT(s.closed_after, 7s);
  }
  const auto [first, last] = std::minmax_element(
      slow.begin(), slow.end(), [](const Slow& a, const Slow& b) { return a.closed_after < b.closed_after; });
  std::printf(
      "[faulty] %d slowloris clients (a byte every %lld ms): closed after %.2f to %.2f s, having sent %zu of "
      "%zu Hello bytes\n",
      kSlow, static_cast<long long>(every.count()), std::chrono::duration<double>(first->closed_after).count(),
      std::chrono::duration<double>(last->closed_after).count(), last->sent, frame->size());
  slow.clear();
  ExpectOnlyTheGoodClientLeft();
  ExpectServed("after the slowloris clients");
  watch.Stop();
  Report("slowloris", watch.peak(), Rss());
  EXPECT_LT(watch.peak(), baseline_ + 16 * kMiB);
}

// Opens `n` connections at once, then greets them all; the server's RSS with them idle. Closes them
// and waits until the server has let them go.
std::size_t IdleRound(FaultyClientTest* t, int n);

TEST_F(FaultyClientTest, AThousandConnectionsAtOnceAreAllGreetedAndCostLittleMemoryIdle) {
  // Ours and the server's sockets, plus room for the files each process already holds.
  const int n = std::min<int>(kThousand, static_cast<int>(file_limit_) - 100);
  if (n < kThousand) std::printf("[faulty] RLIMIT_NOFILE is %zu: %d connections instead of 1000\n", file_limit_, n);
  ASSERT_GT(n, 100);
  RssWatch watch(pid());
  const std::size_t first = IdleRound(this, n);
  const std::size_t after_first = Rss();
  // A second thousand reuses what the first left to the allocator: nothing leaks per connection.
  const std::size_t second = IdleRound(this, n);
  watch.Stop();
  const std::size_t after = Rss();
  const double per_connection_kib = (static_cast<double>(first) - static_cast<double>(baseline_)) / n / 1024;
  std::printf(
      "[faulty] %d idle connections: server RSS %s (%s before: %.1f KiB a connection), %s after they "
      "closed; a second %d: %s, %s after; peak %s\n",
      n, Mib(first).c_str(), Mib(baseline_).c_str(), per_connection_kib, Mib(after_first).c_str(), n,
      Mib(second).c_str(), Mib(after).c_str(), Mib(watch.peak()).c_str());
  // About 8 KiB a connection is measured (the read buffer's untouched pages cost nothing): 32 KiB
  // leaves room for allocator slack and catches a buffer that is filled up front again.
  EXPECT_LT(first, baseline_ + static_cast<std::size_t>(n) * 32 * 1024);
  EXPECT_LT(second, first + 8 * kMiB);
}

std::size_t IdleRound(FaultyClientTest* t, int n) {
  std::vector<std::unique_ptr<RawConnection>> many;
  for (int i = 0; i < n; ++i) {
    many.push_back(std::make_unique<RawConnection>(t->port(), 10s));
    EXPECT_TRUE(many.back()->connected()) << "connection " << i;
  }
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
  for (auto& c : many) EXPECT_TRUE(c->Send(hello));
  int greeted = 0;
  for (auto& c : many) {
    auto reply = c->Receive();
    greeted += reply && reply->has_hello_reply();
  }
  EXPECT_EQ(greeted, n);
  auto counted = t->good_->ServerConnections();
  EXPECT_TRUE(counted.ok()) << counted.status().ToString();
  if (counted.ok()) {
    EXPECT_GE(*counted, n + 2);
  }
  t->ExpectServed("with " + std::to_string(n) + " idle connections");
  std::this_thread::sleep_for(500ms);
  const std::size_t idle = t->Rss();
  many.clear();
  t->ExpectOnlyTheGoodClientLeft();
  t->ExpectServed("after the idle connections closed");
  return idle;
}

TEST_F(FaultyClientTest, WrongProtocolVersionsAreRefusedWhileOthersAreServed) {
  RssWatch watch(pid());
  const std::uint32_t versions[] = {0, 2, 99, std::numeric_limits<std::uint32_t>::max()};
  for (int i = 0; i < 200; ++i) {
    RawConnection c(port());
    ASSERT_TRUE(c.connected());
    auto reply = c.Greet(versions[i % 4]);
    ASSERT_TRUE(reply && reply->has_error()) << "version " << versions[i % 4];
    EXPECT_EQ(reply->error().field(), "protocol_version");
    EXPECT_TRUE(c.ClosedByPeer());
    if (i % 50 == 0) ExpectServed("after " + std::to_string(i + 1) + " wrong versions");
  }
  ExpectOnlyTheGoodClientLeft();
  ExpectServed("after 200 wrong versions");
  watch.Stop();
  Report("200 wrong protocol versions", watch.peak(), Rss());
  EXPECT_LT(watch.peak(), baseline_ + 16 * kMiB);
}

TEST_F(FaultyClientTest, ScenesAndFramesOfABillionCellsAreRefusedWithoutAllocating) {
  RssWatch watch(pid());
  RawConnection greedy(port());
  ASSERT_TRUE(greedy.Greet());
  constexpr int kMax = std::numeric_limits<int>::max();
  const int sizes[][3] = {
      {1000, 1000, 1000}, {65536, 65536, 1}, {kMax, kMax, kMax}, {-1000, -1000, 1000}, {1 << 16, 1 << 15, 1}};
  std::uint64_t id = 10;
  for (const auto& s : sizes) {
    ASSERT_TRUE(greedy.Send(OpenVolume(++id, s[0], s[1], s[2])));
    auto reply = greedy.Receive();
    ASSERT_TRUE(reply && reply->has_error()) << s[0] << " x " << s[1] << " x " << s[2];
    EXPECT_TRUE(reply->error().code() == v1::ERROR_CODE_RESOURCE_EXHAUSTED ||
                reply->error().code() == v1::ERROR_CODE_INVALID_ARGUMENT)
        << reply->error().message();
    EXPECT_EQ(reply->error().field().rfind("spec.n", 0), 0u) << reply->error().field();
    v1::Envelope frame;
    frame.set_request_id(++id);
    auto* r = frame.mutable_get_frame_request();
    r->set_experiment(kSample);
    r->set_time_s(1200);
    r->add_fields("temperature");
    r->set_nx(s[0]);
    r->set_ny(s[1]);
    r->set_nz(s[2]);
    ASSERT_TRUE(greedy.Send(frame));
    auto frame_reply = greedy.Receive();
    ASSERT_TRUE(frame_reply && frame_reply->has_error()) << "frame " << s[0] << " x " << s[1] << " x " << s[2];
  }
  // The same connection still opens a scene of a sensible size.
  ASSERT_TRUE(greedy.Send(OpenVolume(++id, 8, 4, 4)));
  auto opened = greedy.Receive();
  ASSERT_TRUE(opened && opened->has_open_scene_reply());
  // And the client library says so too.
  std::string error;
  auto scenes = ConnectScenes(port(), &error);
  ASSERT_NE(scenes, nullptr) << error;
  auto huge = scenes->OpenScene(Volume({"temperature"}, 1000, 1000, 1000), 0);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.status().code(), StatusCode::kResourceExhausted) << huge.status().ToString();
  ExpectServed("after the billion-cell requests");
  watch.Stop();
  Report("billion-cell scenes and frames", watch.peak(), Rss());
  EXPECT_LT(watch.peak(), baseline_ + 16 * kMiB);
}

}  // namespace
}  // namespace ts::testing
