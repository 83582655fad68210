// Hostile clients against the real tunnelsight-server (a child process, so that the memory measured
// is the server's own), one test per attack of issue 15, findings 3 and 4: messages announced
// large and left unfinished, a message trickled a byte at a time, clients that ask for many large
// frames and never read, a 60 MiB name, and more idle connections than the server has descriptors
// for. Each asserts that the server lives, that a normal client (Hello, then the experiment list)
// is served within a stated time, and, for memory, that the server's VmRSS (sampled every 10 ms)
// stays under a stated bound; the figures are printed with the prefix "[hostile]".
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <thread>

#include "faulty_client_support.h"
#include "stream_support.h"
#include "sweep_flood.h"
#include "test_support.h"
#include "ts/client/client.h"
#include "ts/import/bundle.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"
#include "ts/testing/child_process.h"

namespace ts::testing {
namespace {

namespace v1 = ::tunnelsight::v1;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr const char* kReadToken = "hostile-suite-read-token-0123456789";

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

v1::Envelope Hello(const std::string& token) {
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
  hello.mutable_hello()->set_token(token);
  return hello;
}

v1::Envelope ListExperiments(std::uint64_t id) {
  v1::Envelope e;
  e.set_request_id(id);
  e.mutable_list_experiments_request();
  return e;
}

// A normal client: connects, says Hello (with `token`) and lists the experiments. How long that
// took, or why it failed.
Result<Clock::duration> ServeOnce(std::uint16_t port, const std::string& token = "") {
  const auto start = Clock::now();
  RawConnection c(port, 2s);
  if (!c.connected()) return Status::Unavailable("cannot connect");
  if (!c.Send(Hello(token))) return Status::Unavailable("cannot send the hello");
  auto hello = c.Receive();
  if (!hello) return Status::Unavailable("no answer to the hello");
  if (hello->has_error()) return Status::Unavailable("hello refused: " + hello->error().message());
  if (!c.Send(ListExperiments(2))) return Status::Unavailable("cannot send the request");
  auto list = c.Receive();
  if (!list) return Status::Unavailable("no answer to the list");
  if (!list->has_list_experiments_reply()) return Status::Unavailable("the list failed");
  bool found = false;
  for (const auto& e : list->list_experiments_reply().experiments()) found = found || e.name() == kSample;
  if (!found) return Status::Unavailable("the sample is missing from the list");
  return Clock::now() - start;
}

// Tries ServeOnce until it succeeds or `within` passes; the latency of the success.
Result<Clock::duration> ServedWithin(std::uint16_t port, std::chrono::milliseconds within,
                                     const std::string& token = "") {
  const auto deadline = Clock::now() + within;
  Result<Clock::duration> last = Status::Unavailable("not tried");
  while (Clock::now() < deadline) {
    last = ServeOnce(port, token);
    if (last.ok()) return last;
    std::this_thread::sleep_for(50ms);
  }
  return last;
}

// The lines of `file` containing `needle`.
int CountLines(const std::filesystem::path& file, const std::string& needle, std::size_t* longest = nullptr) {
  std::ifstream in(file);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (longest) *longest = std::max(*longest, line.size());
    n += line.find(needle) != std::string::npos;
  }
  return n;
}

class HostileClientTest : public ::testing::Test {
 public:
  // Starts the server with `extra` flags; `wrapper` (e.g. prlimit) runs it when not empty.
  void StartServer(std::vector<std::string> extra, std::vector<std::string> wrapper = {}) {
    (void)RaiseOpenFileLimit(1024);
    const auto db = dir_.path() / "experiments.db";
    ASSERT_TRUE(MakeSampleDatabase(db).ok());
    std::vector<std::string> args = {"--db", db.string(), "--threads", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::filesystem::path binary = TS_SERVER_BIN;
    if (!wrapper.empty()) {
      binary = wrapper.front();
      std::vector<std::string> wrapped(wrapper.begin() + 1, wrapper.end());
      wrapped.push_back(TS_SERVER_BIN);
      wrapped.insert(wrapped.end(), args.begin(), args.end());
      args = std::move(wrapped);
    }
    auto server = ts::testing::StartServer(binary, args, stderr_file());
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::move(server).value();
    ASSERT_TRUE(ServedWithin(port(), 5s).ok() || !extra.empty());
    baseline_ = Rss();
    ASSERT_GT(baseline_, 0u);
    cpu_at_start_ = bench::ProcessCpuSeconds(pid()).value();
    started_at_ = Clock::now();
  }
  // The server's CPU over the test, from its start (the attack and the normal client's checks).
  void TearDown() override {
    if (!server_.process) return;
    auto cpu = bench::ProcessCpuSeconds(pid());
    if (!cpu.ok()) return;
    const double seconds = Ms(Clock::now() - started_at_) / 1000;
    std::printf("[hostile] %s: server CPU %.2f s in %.1f s (%.2f cores)\n",
                ::testing::UnitTest::GetInstance()->current_test_info()->name(), *cpu - cpu_at_start_, seconds,
                (*cpu - cpu_at_start_) / seconds);
  }
  std::filesystem::path stderr_file() const { return dir_.path() / "stderr.txt"; }
  std::size_t Rss() const { return ResidentBytes(server_.process->pid()); }
  pid_t pid() const { return server_.process->pid(); }
  std::uint16_t port() const { return server_.port; }
  // The normal client served within 2 s; its latency.
  Clock::duration ExpectServed(const std::string& when, const std::string& token = "") {
    auto served = ServedWithin(port(), 2s, token);
    EXPECT_TRUE(served.ok()) << when << ": " << served.status().ToString();
    return served.ok() ? *served : Clock::duration::max();
  }
  // Waits up to `within` for the server's RSS to fall under `bound`; the last value seen.
  std::size_t RssFallsUnder(std::size_t bound, std::chrono::milliseconds within) const {
    const auto deadline = Clock::now() + within;
    std::size_t rss = Rss();
    while (rss >= bound && Clock::now() < deadline) {
      std::this_thread::sleep_for(50ms);
      rss = Rss();
    }
    return rss;
  }
  void ExpectAlive() {
    EXPECT_GT(Rss(), 0u) << "the server exited";  // a process that ended has no VmRSS
  }

  TempDir dir_{"hostile"};
  ServerChild server_;
  std::size_t baseline_ = 0;
  double cpu_at_start_ = 0;
  Clock::time_point started_at_;
};

// Finding 1: a GetFrameRequest whose cell count, nx * ny * nz = 2^21 * 2^21 * 2^22, wraps a 64-bit
// product to 0 crashed the server. It is refused naming the limit, and the server lives.
TEST_F(HostileClientTest, AFrameWhoseCellCountWrapsIsRefusedAndTheServerLives) {
  StartServer({});
  RawConnection c(port(), 10s);
  ASSERT_TRUE(c.connected());
  ASSERT_TRUE(c.Send(Hello("")));
  ASSERT_TRUE(c.Receive());
  v1::Envelope frame;
  frame.set_request_id(2);
  auto* r = frame.mutable_get_frame_request();
  r->set_experiment(kSample);
  r->set_time_s(600);
  r->add_fields("temperature");
  r->set_nx(2'097'152);
  r->set_ny(2'097'152);
  r->set_nz(4'194'304);
  ASSERT_TRUE(c.Send(frame));
  auto reply = c.Receive();
  ASSERT_TRUE(reply.has_value()) << "no reply: the server died or hung up";
  ASSERT_TRUE(reply->has_error());
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED) << reply->error().message();
  EXPECT_NE(reply->error().message().find("4000000"), std::string::npos) << reply->error().message();
  ExpectAlive();
  const auto latency = ExpectServed("after the wrapping frame");
  std::printf("[hostile] a 2^64-cell frame: refused (%s); normal client %.1f ms\n", reply->error().message().c_str(),
              Ms(latency));
}

// Finding 2: four connections each pipeline sixteen sweeps at the limits (about 2 minutes of the
// server's two workers) and never read. Another client's one-point probes are answered within
// 250 ms at p99 meanwhile (the benchmark's target, 50 ms, is docs/bench/fairness.md's); once the
// four close, the server stops computing for them within the close grace (5 s) and 3 s more, and
// the probes are as fast as before.
TEST_F(HostileClientTest, PipelinedSweepsNeitherStarveOthersNorOutliveTheirConnections) {
  StartServer({});
  auto experiment = import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / "memorial-615b");
  ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
  auto sweep = bench::SweepAtTheLimits(*experiment);
  ASSERT_TRUE(sweep.ok()) << sweep.status().ToString();
  auto connected = client::Client::Connect("127.0.0.1", port(), 10s);
  ASSERT_TRUE(connected.ok()) << connected.status().ToString();
  client::Client& prober = **connected;
  client::ProbeRequest probe;
  probe.experiment = kSample;
  probe.time_s = 600;
  probe.points = {{100, 0, 1.6}};
  // Probes for `length`; their latencies, sorted.
  auto probes = [&](Clock::duration length) {
    std::vector<double> ms;
    for (const auto end = Clock::now() + length; Clock::now() < end;) {
      const auto t0 = Clock::now();
      auto got = prober.Probe(probe);
      EXPECT_TRUE(got.ok()) << got.status().ToString();
      if (!got.ok()) break;
      ms.push_back(Ms(Clock::now() - t0));
    }
    std::sort(ms.begin(), ms.end());
    return ms;
  };
  auto p99 = [](const std::vector<double>& ms) { return ms.empty() ? 1e9 : ms[(ms.size() * 99) / 100]; };
  const auto idle = probes(1s);

  auto flood = bench::SweepFlood::Start(port(), 4, 16, sweep->request);
  ASSERT_TRUE(flood.ok()) << flood.status().ToString();
  const double cpu_before = bench::ProcessCpuSeconds(pid()).value();
  const auto flood_start = Clock::now();
  const auto flooded = probes(5s);
  const double flood_cores = (bench::ProcessCpuSeconds(pid()).value() - cpu_before) / (Ms(Clock::now() - flood_start) / 1000);
  (*flood)->Close();
  auto quiet = bench::WaitUntilQuiet(pid(), 20s);
  ASSERT_TRUE(quiet.ok()) << "the server kept computing for the closed connections";
  const auto after = probes(1s);
  ExpectAlive();
  std::printf(
      "[hostile] 4 x 16 pipelined sweeps at the limits (%zu departures x %zu sub-steps each, %zu bytes sent): probe "
      "p99 %.2f ms idle, %.2f ms under the flood (%zu probes, max %.1f ms, server %.2f cores), %.2f ms after; the "
      "server quiet %.2f s after the flood closed\n",
      sweep->departures, sweep->steps_per_walk, (*flood)->bytes_sent(), p99(idle), p99(flooded), flooded.size(),
      flooded.empty() ? 0.0 : flooded.back(), flood_cores, p99(after), Ms(*quiet) / 1000);
  EXPECT_LT(p99(flooded), 250);
  EXPECT_GT(flooded.size(), 100u);
  EXPECT_LT(*quiet, 8s);
  EXPECT_LT(p99(after), 50);
}

// Finding 3a: sixteen connections announce a 64 MiB message each and send 63 MiB of it, then
// stall. The server-wide buffer (--max-buffered-mib 64 here) refuses those that would pass it;
// the one it took is closed by the message deadline (--message-timeout 8: long enough for its
// 63 MiB to arrive whole on a loaded CI machine before the deadline closes it, so that the
// server's error reply is not lost to a reset of a connection still sending).
TEST_F(HostileClientTest, StalledLargeMessagesAreBoundedServerWideAndExpire) {
  StartServer({"--max-buffered-mib", "64", "--message-timeout", "8"});
  constexpr int kConnections = 16;
  constexpr std::size_t kAnnounced = 64 * kMiB, kSent = 63 * kMiB;
  RssWatch watch(pid());
  const std::string chunk(kMiB, 'x');
  std::vector<std::unique_ptr<RawConnection>> stalled;
  std::vector<std::size_t> sent(kConnections, 0);
  const auto start = Clock::now();
  for (int i = 0; i < kConnections; ++i) {
    auto c = std::make_unique<RawConnection>(port(), 20s);
    ASSERT_TRUE(c->connected());
    auto hello = c->Greet();
    ASSERT_TRUE(hello && hello->has_hello_reply());
    if (c->SendBytes(proto::EncodeLength(kAnnounced))) {
      while (sent[i] < kSent && c->SendBytes(chunk)) sent[i] += chunk.size();
    }
    stalled.push_back(std::move(c));
  }
  const auto sent_after = Clock::now() - start;
  const auto latency = ExpectServed("while 16 large messages stall");
  const std::size_t stalled_rss = Rss();
  // Those refused were told so, naming the limit; the one taken is closed by the deadline.
  int refused = 0, expired = 0;
  for (auto& c : stalled) {
    auto reply = c->Receive();
    if (!reply || !reply->has_error()) continue;
    refused += reply->error().message().find("--max-buffered-mib") != std::string::npos;
    expired += reply->error().message().find("--message-timeout") != std::string::npos;
  }
  const auto closed_after = Clock::now() - start;
  EXPECT_GE(refused, kConnections - 2) << "refusals naming --max-buffered-mib";
  EXPECT_GE(expired, 1) << "closes naming --message-timeout";
  stalled.clear();
  const std::size_t after = RssFallsUnder(baseline_ + 32 * kMiB, 10s);
  watch.Stop();
  ExpectAlive();
  ExpectServed("after the stalled messages");
  std::printf(
      "[hostile] 16 x 63 MiB stalled messages (--max-buffered-mib 64): sent in %.0f ms, %d refused, %d expired "
      "after %.1f s; server RSS %s before, %s stalled, peak %s, %s after; a normal client served in %.1f ms\n",
      Ms(sent_after), refused, expired, Ms(closed_after) / 1000, Mib(baseline_).c_str(), Mib(stalled_rss).c_str(),
      Mib(watch.peak()).c_str(), Mib(after).c_str(), Ms(latency));
  // The budget, its decoder's growth (up to twice what it holds) and one read buffer each.
  EXPECT_LT(watch.peak(), baseline_ + 2 * 64 * kMiB + 32 * kMiB);
  EXPECT_LT(after, baseline_ + 32 * kMiB);
}

// Finding 3a: a message trickled a byte every 50 ms keeps the connection busy, but not alive: it
// must arrive whole within --message-timeout (2 s here) of its first byte.
TEST_F(HostileClientTest, ATrickledMessageIsClosedByTheMessageDeadline) {
  StartServer({"--message-timeout", "2"});
  RawConnection c(port(), 50ms);
  ASSERT_TRUE(c.Greet());
  ASSERT_TRUE(c.SendBytes(proto::EncodeLength(1000)));
  const auto start = Clock::now();
  std::optional<v1::Envelope> reply;
  std::size_t trickled = 0;
  while (!reply && Clock::now() - start < 10s) {
    if (trickled < 999 && c.SendBytes("x")) ++trickled;
    reply = c.Receive();  // waits 50 ms at most
  }
  const auto closed_after = Clock::now() - start;
  ASSERT_TRUE(reply && reply->has_error()) << "no reply within 10 s";
  EXPECT_NE(reply->error().message().find("--message-timeout"), std::string::npos) << reply->error().message();
  EXPECT_GE(closed_after, 1500ms);
  EXPECT_LT(closed_after, 6s);
  EXPECT_TRUE(c.ClosedByPeer());
  ExpectAlive();
  const auto latency = ExpectServed("after the trickle");
  std::printf("[hostile] a message trickled a byte every 50 ms: closed after %.2f s (%zu bytes sent); normal client %.1f ms\n",
              Ms(closed_after) / 1000, trickled, Ms(latency));
}

// Finding 3b: eight connections ask for 16 frames of 4 MB each and never read. Replies queued
// for them are bounded per connection (8 MiB here) and server-wide (24 MiB here): the rest are
// refused with an error naming the limit, and what they held is given back when they close.
TEST_F(HostileClientTest, ClientsThatNeverReadTheirFramesHoldBoundedMemory) {
  StartServer({"--max-queued-mib", "24", "--max-queued-mib-per-connection", "8"});
  constexpr int kConnections = 8, kFrames = 16;
  RssWatch watch(pid());
  std::vector<std::unique_ptr<RawConnection>> greedy;
  std::uint64_t id = 10;
  for (int i = 0; i < kConnections; ++i) {
    auto c = std::make_unique<RawConnection>(port(), 10s);
    ASSERT_TRUE(c->Greet());
    for (int f = 0; f < kFrames; ++f) {
      v1::Envelope frame;
      frame.set_request_id(++id);
      auto* r = frame.mutable_get_frame_request();
      r->set_experiment(kSample);
      r->set_time_s(600 + 60 * f);
      r->add_fields("temperature");
      r->set_nx(100);
      r->set_ny(100);
      r->set_nz(100);  // 4 MB of float32 a frame
      ASSERT_TRUE(c->Send(frame));
    }
    greedy.push_back(std::move(c));
  }
  // Every frame is answered (queued or refused): the request log has a line for each.
  const auto start = Clock::now();
  while (CountLines(stderr_file(), "kind=get_frame") < kConnections * kFrames && Clock::now() - start < 120s) {
    std::this_thread::sleep_for(100ms);
  }
  const auto computed_after = Clock::now() - start;
  ASSERT_GE(CountLines(stderr_file(), "kind=get_frame"), kConnections * kFrames) << "frames not all answered in 120 s";
  const int refusals = CountLines(stderr_file(), "kind=send_queue");
  const std::size_t stuck_rss = Rss();
  const auto latency = ExpectServed("while 8 clients never read");
  greedy.clear();
  // What they held goes back to the system (the server trims its heap after such a fall).
  const auto closed_at = Clock::now();
  const std::size_t after = RssFallsUnder(baseline_ + 8 * kMiB, 10s);
  const auto fell_after = Clock::now() - closed_at;
  watch.Stop();
  ExpectAlive();
  ExpectServed("after the never-reading clients left");
  std::printf(
      "[hostile] 8 never-reading clients x 16 frames of 4 MB (--max-queued-mib 24, per connection 8): computed in "
      "%.1f s, %d replies refused; server RSS %s before, %s stuck, peak %s, %s after they closed; normal client "
      "%.1f ms; RSS back under baseline + 8 MiB %.1f s after they closed\n",
      Ms(computed_after) / 1000, refusals, Mib(baseline_).c_str(), Mib(stuck_rss).c_str(), Mib(watch.peak()).c_str(),
      Mib(after).c_str(), Ms(latency), Ms(fell_after) / 1000);
  EXPECT_GT(refusals, 0);
  // Queued replies (24 MiB) plus the frames being computed and framed on the two workers.
  EXPECT_LT(watch.peak(), baseline_ + 24 * kMiB + 96 * kMiB);
  EXPECT_LT(stuck_rss, baseline_ + 24 * kMiB + 48 * kMiB);
  EXPECT_LT(after, baseline_ + 8 * kMiB);
}

// Finding 3c: a 60 MiB experiment name is refused naming the field and --max-string-bytes; the
// reply and every log line stay short, and the connection stays usable.
TEST_F(HostileClientTest, AHugeNameIsRefusedAndNeverEchoed) {
  StartServer({});
  RssWatch watch(pid());
  RawConnection c(port(), 10s);
  ASSERT_TRUE(c.Greet());
  v1::Envelope metadata;
  metadata.set_request_id(7);
  metadata.mutable_get_metadata_request()->set_experiment(std::string(60 * kMiB, 'n'));
  ASSERT_TRUE(c.Send(metadata));
  metadata.Clear();
  auto reply = c.Receive();
  ASSERT_TRUE(reply && reply->has_error());
  EXPECT_EQ(reply->request_id(), 7u);
  EXPECT_EQ(reply->error().code(), v1::ERROR_CODE_INVALID_ARGUMENT);
  EXPECT_EQ(reply->error().field(), "experiment");
  EXPECT_NE(reply->error().message().find("--max-string-bytes"), std::string::npos) << reply->error().message();
  EXPECT_LT(reply->ByteSizeLong(), 2048u);
  ASSERT_TRUE(c.Send(ListExperiments(8)));
  auto list = c.Receive();
  ASSERT_TRUE(list && list->has_list_experiments_reply()) << "the connection is still usable";
  const auto latency = ExpectServed("after a huge name");
  watch.Stop();
  ExpectAlive();
  std::size_t longest = 0;
  (void)CountLines(stderr_file(), "", &longest);
  std::printf("[hostile] a 60 MiB name: refused (%zu-byte reply), longest log line %zu bytes; server RSS %s before, "
              "peak %s; normal client %.1f ms\n",
              reply->ByteSizeLong(), longest, Mib(baseline_).c_str(), Mib(watch.peak()).c_str(), Ms(latency));
  EXPECT_LT(longest, 2048u);
  // The message's buffer (growing to twice its size at worst) and its parsed copy.
  EXPECT_LT(watch.peak(), baseline_ + 256 * kMiB);
}

// Finding 4: under an open-files limit of 200 (prlimit) the server derives --max-connections
// (200 - 64) / 2 = 68; 120 tokenless connections on a --require-read-token server take the slots
// (the rest are refused naming the limit), are closed --unauthenticated-timeout (3 s here) after
// their Hello, and a client with a token is then served; no "accept failed" flood in the log.
TEST_F(HostileClientTest, IdleConnectionsCannotLockOutClientsWithTokens) {
  const auto tokens = dir_.path() / "tokens.txt";
  {
    std::ofstream out(tokens);
    out << kReadToken << " read\n";
  }
  ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
  if (!std::filesystem::exists("/usr/bin/prlimit")) GTEST_SKIP() << "no /usr/bin/prlimit";
  StartServer({"--tokens", tokens.string(), "--require-read-token", "--unauthenticated-timeout", "3"},
              {"/usr/bin/prlimit", "--nofile=200:200"});
  constexpr int kIdle = 120, kLimit = (200 - 64) / 2;
  const auto start = Clock::now();
  std::vector<std::unique_ptr<RawConnection>> idle;
  int greeted = 0, refused = 0;
  for (int i = 0; i < kIdle; ++i) {
    auto c = std::make_unique<RawConnection>(port(), 5s);
    ASSERT_TRUE(c->connected()) << "connection " << i;
    (void)c->Send(Hello(""));
    auto reply = c->Receive();
    if (reply && reply->has_hello_reply()) {
      EXPECT_EQ(reply->hello_reply().role(), "none");
      ++greeted;
    } else if (reply && reply->has_error()) {
      const std::string& m = reply->error().message();
      EXPECT_NE(m.find("--max-connections"), std::string::npos) << m;
      EXPECT_NE(m.find(std::to_string(kLimit)), std::string::npos) << m;
      ++refused;
    }
    idle.push_back(std::move(c));
  }
  const auto opened_in = Clock::now() - start;
  // Slots free up 3 s after a Hello: all at the limit only when the loop was faster than that.
  if (opened_in < 3s) {
    EXPECT_LE(greeted, kLimit);
  }
  EXPECT_GE(greeted, kLimit - 8);  // a few slots may still be closing
  EXPECT_EQ(greeted + refused, kIdle);
  // The token holder is served once the tokenless ones are closed, 3 s after their Hello.
  const auto served = ServedWithin(port(), 8s, kReadToken);
  ASSERT_TRUE(served.ok()) << served.status().ToString();
  const auto served_after = Clock::now() - start;
  int closed_unauthenticated = 0;
  for (auto& c : idle) {
    auto reply = c->Receive();
    closed_unauthenticated += reply && reply->has_error() &&
                              reply->error().message().find("--unauthenticated-timeout") != std::string::npos;
  }
  idle.clear();
  ExpectAlive();
  const auto latency = ExpectServed("after the idle connections", kReadToken);
  const int accept_failures = CountLines(stderr_file(), "accept failed");
  std::printf(
      "[hostile] %d tokenless idle connections, limit %d: %d greeted, %d refused, %d closed by "
      "--unauthenticated-timeout; a token holder served %.2f s after the first, in %.1f ms; %d accept-failure "
      "lines\n",
      kIdle, kLimit, greeted, refused, closed_unauthenticated, Ms(served_after) / 1000, Ms(*served), accept_failures);
  EXPECT_LT(served_after, 10s);
  EXPECT_GE(closed_unauthenticated, greeted - 2);
  EXPECT_LE(accept_failures, 2);
  EXPECT_LT(latency, 2s);
}

}  // namespace
}  // namespace ts::testing
