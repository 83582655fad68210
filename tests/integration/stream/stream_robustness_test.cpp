// The server's limits while streaming: a client that stops reading holds nobody back and does not
// grow the server's memory past its queue; malformed, truncated and oversized messages close only
// their own connection; shutdown (in process and by SIGTERM) is clean while streams run; the Hello
// token is checked and the role reported.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "stream_support.h"
#include "test_support.h"
#include "ts/auth/token_table.h"
#include "ts/proto/envelope.h"
#include "ts/testing/child_process.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;
using client::PlaybackCommand;

// Seeks `scene` to `t` and waits for the keyframe at or before it.
bool SeekAndReceive(client::SceneClient& c, const client::SceneInfo& info, double t, std::chrono::milliseconds within) {
  if (!c.Playback(info.scene_id, PlaybackCommand::Seek(t)).ok()) return false;
  const auto lo =
      static_cast<std::uint32_t>(std::upper_bound(info.keyframe_times_s.begin(), info.keyframe_times_s.end(), t) -
                                 info.keyframe_times_s.begin() - 1);
  return WaitForKeyframe(c, info.scene_id, lo, within).has_value();
}

TEST(StreamRobustnessTest, AClientThatStopsReadingHoldsNobodyBackAndGrowsNoServerMemory) {
  TempDir dir("slow-reader");
  const auto db = dir.path() / "experiments.db";
  ASSERT_TRUE(MakeSampleDatabase(db).ok());
  auto server = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  const int pid = ChildPid("tunnelsight-server");
  ASSERT_GT(pid, 0);

  // Frames of 2,000,000 points, 8 MB each in float32.
  constexpr int kNx = 500, kNy = 40, kNz = 100;
  constexpr std::size_t kFrameBytes = std::size_t{kNx} * kNy * kNz * 4;
  std::string error;
  {
    // Warm the frame cache with every frame the slow client will ask for, reading them all.
    auto warm = ConnectScenes(server->port, &error);
    ASSERT_NE(warm, nullptr) << error;
    auto info = warm->OpenScene(Volume({"temperature"}, kNx, kNy, kNz), 0);
    ASSERT_TRUE(info.ok());
    ASSERT_EQ(KeyframesUntil(
                  *warm, info->scene_id, [](const auto& ks) { return ks.size() >= 3; }, 120s)
                  .size(),
              3u);
    ASSERT_TRUE(warm->Playback(info->scene_id, PlaybackCommand::Seek(2400)).ok());
    ASSERT_EQ(KeyframesUntil(
                  *warm, info->scene_id, [](const auto& ks) { return ks.size() >= 4; }, 120s)
                  .size(),
              4u);
  }
  std::this_thread::sleep_for(500ms);
  const std::size_t before = ResidentBytes(pid);
  ASSERT_GT(before, 0u);

  // The slow client: it opens the big scene and seeks back and forth, and never reads a byte. Each
  // seek (spaced so that its keyframe is made and pushed) makes the server push another keyframe;
  // without replacement every one of them would stay queued.
  RawConnection slow(server->port, 1s);
  ASSERT_TRUE(slow.connected());
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(1);
  ASSERT_TRUE(slow.Send(hello));
  ASSERT_TRUE(slow.Send(OpenRequest(2, WireVolume(kNx, kNy, kNz), 0)));
  // Another client streams meanwhile, as usual.
  auto fast = ConnectScenes(server->port, &error);
  ASSERT_NE(fast, nullptr) << error;
  auto section = fast->OpenScene(Section({"temperature"}, 600, 16, 16), 600);
  ASSERT_TRUE(section.ok());
  std::thread seeker([&] {
    for (std::uint64_t i = 0; i < 16; ++i) {
      std::this_thread::sleep_for(150ms);
      if (!slow.Send(SeekRequest(3 + i, 1, i % 2 ? 0 : 2400))) return;
    }
  });
  for (double t : {900.0, 1800.0, 300.0, 2100.0}) {
    EXPECT_TRUE(SeekAndReceive(*fast, *section, t, 5s)) << "seek to " << t;
    std::this_thread::sleep_for(300ms);
  }
  seeker.join();

  std::this_thread::sleep_for(1s);
  const std::size_t after = ResidentBytes(pid);
  // What the stuck connection may hold: the frame being written and one replaceable push, plus
  // a frame being composed; without replacement each of the 16 seeks leaves one more (measured:
  // +114 MiB without, +15 MiB with, on Debian 12 / GCC 12 Debug).
  const std::size_t bound = 4 * kFrameBytes + (std::size_t{16} << 20);
  EXPECT_LT(after, before + bound) << "server RSS grew from " << before / (1 << 20) << " MiB to " << after / (1 << 20)
                                   << " MiB";
  EXPECT_TRUE(fast->status().ok());
  EXPECT_TRUE(SeekAndReceive(*fast, *section, 1200, 5s));
}

class StreamRobustnessServerTest : public ::testing::Test {
 protected:
  void StartServer(const std::function<void(server::ServerConfig&)>& tweak = {}) {
    std::string error;
    server_ = TestServer::Start(&error, tweak);
    ASSERT_NE(server_, nullptr) << error;
  }
  std::unique_ptr<client::SceneClient> Connect(client::SceneClientOptions options = {}) {
    std::string error;
    auto c = ConnectScenes(server_->port(), &error, std::move(options));
    EXPECT_NE(c, nullptr) << error;
    return c;
  }
  std::unique_ptr<TestServer> server_;
};

// A client streaming a looping 16x playback, counting its keyframes.
struct Streamer {
  std::atomic<int> keyframes{0};
  std::unique_ptr<client::SceneClient> client;
  client::SceneInfo info;

  void Start(std::uint16_t port) {
    client::SceneClientOptions options;
    options.on_keyframe = [this](client::Keyframe) { ++keyframes; };
    std::string error;
    client = ConnectScenes(port, &error, options);
    ASSERT_NE(client, nullptr) << error;
    auto opened = client->OpenScene(Section({"temperature", "co"}, 616, 16, 16), 0);
    ASSERT_TRUE(opened.ok());
    info = *opened;
    ASSERT_TRUE(client->Playback(info.scene_id, PlaybackCommand::Loop(true)).ok());
    ASSERT_TRUE(client->Playback(info.scene_id, PlaybackCommand::Speed(16)).ok());
    ASSERT_TRUE(client->Playback(info.scene_id, PlaybackCommand::Play()).ok());
  }
  // Whether more keyframes arrive within `within`.
  bool StillStreaming(std::chrono::milliseconds within) {
    const int seen = keyframes.load();
    const auto deadline = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < deadline) {
      if (keyframes.load() > seen) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
};

TEST_F(StreamRobustnessServerTest, MalformedTruncatedAndOversizedMessagesCloseOnlyTheirConnection) {
  StartServer();
  Streamer streamer;
  streamer.Start(server_->port());
  ASSERT_TRUE(streamer.StillStreaming(5s));

  {
    RawConnection garbage(server_->port());
    ASSERT_TRUE(garbage.Greet());
    const std::string junk(40, '\xfe');
    ASSERT_TRUE(garbage.SendBytes(proto::EncodeLength(junk.size()) + junk));
    auto reply = garbage.Receive();
    ASSERT_TRUE(reply && reply->has_error());
    EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_INVALID_ARGUMENT);
    EXPECT_TRUE(garbage.ClosedByPeer());
  }
  {
    RawConnection truncated(server_->port());
    ASSERT_TRUE(truncated.Greet());
    ASSERT_TRUE(truncated.SendBytes(proto::EncodeLength(100) + std::string(10, '\x08')));
    ASSERT_TRUE(truncated.Shutdown());
    auto reply = truncated.Receive();
    ASSERT_TRUE(reply && reply->has_error());
    EXPECT_NE(reply->error().message().find("ended inside a message"), std::string::npos) << reply->error().message();
    EXPECT_TRUE(truncated.ClosedByPeer());
  }
  {
    RawConnection oversized(server_->port());
    ASSERT_TRUE(oversized.Greet());
    ASSERT_TRUE(oversized.SendBytes(proto::EncodeLength(proto::kMaxMessageBytes + 1)));
    auto reply = oversized.Receive();
    ASSERT_TRUE(reply && reply->has_error());
    EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
    EXPECT_TRUE(oversized.ClosedByPeer());
  }
  {
    // A well-formed scene too big to serve is an error reply; that connection stays.
    RawConnection greedy(server_->port());
    ASSERT_TRUE(greedy.Greet());
    ASSERT_TRUE(greedy.Send(OpenRequest(5, WireVolume(1000, 100, 100), 0)));
    auto reply = greedy.Receive();
    ASSERT_TRUE(reply && reply->has_error());
    EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
    EXPECT_EQ(reply->error().field(), "spec.nx");
    ASSERT_TRUE(greedy.Send(OpenRequest(6, WireVolume(8, 4, 4), 0)));
    auto opened = greedy.Receive();
    ASSERT_TRUE(opened && opened->has_open_scene_reply());
  }
  EXPECT_TRUE(streamer.StillStreaming(5s));
  EXPECT_TRUE(streamer.client->status().ok());
}

TEST_F(StreamRobustnessServerTest, ShutdownWhileStreamingFinishesInFlightRepliesAndStopsStreams) {
  StartServer();
  std::vector<std::unique_ptr<Streamer>> streamers;
  for (int i = 0; i < 3; ++i) {
    streamers.push_back(std::make_unique<Streamer>());
    streamers.back()->Start(server_->port());
  }
  for (auto& s : streamers) ASSERT_TRUE(s->StillStreaming(5s));
  // A reply still being computed when the shutdown begins: a big frame.
  RawConnection busy(server_->port(), 30s);
  ASSERT_TRUE(busy.Greet());
  v1::Envelope frame;
  frame.set_request_id(9);
  auto* r = frame.mutable_get_frame_request();
  r->set_experiment(kSample);
  r->set_time_s(1200);
  r->add_fields("temperature");
  r->set_nx(400);
  r->set_ny(40);
  r->set_nz(100);
  ASSERT_TRUE(busy.Send(frame));
  std::this_thread::sleep_for(50ms);

  const auto started = std::chrono::steady_clock::now();
  std::chrono::steady_clock::duration took{};
  std::thread shutdown([&] {
    server_->server().Shutdown();
    took = std::chrono::steady_clock::now() - started;
  });
  auto reply = busy.Receive();  // read while the server drains: a reply must be read to be sent
  shutdown.join();
  // Well inside the 5 s grace: the drain finished instead of timing out.
  EXPECT_LT(took, 4s);
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->has_get_frame_reply()) << (reply->has_error() ? reply->error().message() : "");
  EXPECT_TRUE(busy.ClosedByPeer());
  for (auto& s : streamers) {
    EXPECT_FALSE(s->StillStreaming(1s));
    EXPECT_FALSE(s->client->status().ok());
  }
  server_.reset();
}

TEST(StreamShutdownTest, SigtermWhileStreamingExitsCleanly) {
  TempDir dir("sigterm");
  const auto db = dir.path() / "experiments.db";
  ASSERT_TRUE(MakeSampleDatabase(db).ok());
  auto server = StartServer(TS_SERVER_BIN, {"--db", db.string()}, dir.path() / "stderr.txt");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  std::vector<std::unique_ptr<Streamer>> streamers;
  for (int i = 0; i < 2; ++i) {
    streamers.push_back(std::make_unique<Streamer>());
    streamers.back()->Start(server->port);
  }
  for (auto& s : streamers) ASSERT_TRUE(s->StillStreaming(5s));
  auto code = server->process->Terminate(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  EXPECT_EQ(*code, 0);
  const std::string err = ReadAll(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("SIGTERM, shutting down"), std::string::npos) << err;
  EXPECT_NE(err.find("stopped"), std::string::npos) << err;
  for (auto& s : streamers) EXPECT_FALSE(s->StillStreaming(1s));
}

// A token check as the server's --tokens makes it: one write token, no token reads.
Result<auth::Grant> TestTokens(std::string_view token) {
  if (token.empty()) return auth::Grant{auth::Role::kRead, ""};
  if (token == "write-token-0123456789") return auth::Grant{auth::Role::kWrite, "line1"};
  return Status::PermissionDenied("the token is not valid");
}

v1::Envelope HelloWithToken(const std::string& token) {
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(1);
  hello.mutable_hello()->set_token(token);
  return hello;
}

TEST_F(StreamRobustnessServerTest, AWrongTokenIsRefusedAtHelloAndTheConnectionClosed) {
  StartServer([](server::ServerConfig& c) { c.session.authenticate = TestTokens; });
  RawConnection c(server_->port());
  ASSERT_TRUE(c.Send(HelloWithToken("not-a-token-at-all-000")));
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_PERMISSION_DENIED);
  EXPECT_EQ(reply->error().field(), "token");
  EXPECT_TRUE(c.ClosedByPeer());
}

TEST_F(StreamRobustnessServerTest, HelloReplyNamesTheRoleOfTheToken) {
  StartServer([](server::ServerConfig& c) { c.session.authenticate = TestTokens; });
  RawConnection writer(server_->port());
  ASSERT_TRUE(writer.Send(HelloWithToken("write-token-0123456789")));
  auto reply = writer.Receive();
  ASSERT_TRUE(reply && reply->has_hello_reply());
  EXPECT_EQ(reply->hello_reply().role(), "write");
  auto reader = Connect();
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->role(), "read");
}

TEST_F(StreamRobustnessServerTest, WithoutATokenCheckEveryoneReads) {
  StartServer();
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->role(), "read");
}

TEST_F(StreamRobustnessServerTest, RoleNoneMayNotStream) {
  StartServer([](server::ServerConfig& c) {
    c.session.authenticate = [](std::string_view) -> Result<auth::Grant> { return auth::Grant{auth::Role::kNone, ""}; };
  });
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->role(), "none");
  auto opened = c->OpenScene(Section({"temperature"}, 600, 4, 4), 600);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.status().code(), StatusCode::kPermissionDenied);
}

}  // namespace
}  // namespace ts::testing
