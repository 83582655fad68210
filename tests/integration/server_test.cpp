// The client library against the in-process server: the paths the viewer and CLI take.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "test_support.h"
#include "ts/client/client.h"
#include "ts/server/limits.h"

namespace ts::testing {
namespace {

using Clock = std::chrono::steady_clock;

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    server_ = TestServer::Start(&error);
    ASSERT_NE(server_, nullptr) << error;
  }
  std::unique_ptr<client::Client> Connect() {
    auto c = client::Client::Connect("127.0.0.1", server_->port());
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return c.ok() ? std::move(c).value() : nullptr;
  }
  static client::FrameRequest Request(double t) {
    client::FrameRequest r;
    r.experiment = "memorial-615b";
    r.time_s = t;
    return r;
  }
  std::unique_ptr<TestServer> server_;
};

TEST_F(ServerTest, HandshakeReportsTheServerVersion) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->server_version().rfind("tunnelsight-server/", 0), 0u) << c->server_version();
}

TEST_F(ServerTest, ListsTheSampleExperiment) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto list = c->ListExperiments();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ((*list)[0].name, "memorial-615b");
  EXPECT_GT((*list)[0].sensor_count, 100);
  EXPECT_GT((*list)[0].end_time_s, (*list)[0].start_time_s);
}

TEST_F(ServerTest, MetadataDescribesTheTunnelSensorsAndKeyframes) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto m = c->GetMetadata("memorial-615b");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_DOUBLE_EQ(m->tunnel_size_m[0], 853.4);
  EXPECT_DOUBLE_EQ(m->fire_base_centre_m[0], 616.65);
  EXPECT_EQ(m->ventilation_kind, "longitudinal");
  ASSERT_TRUE(m->ventilation_velocity_m_s.has_value());
  EXPECT_EQ(m->ranges.at("temperature_c").second, 1100.0);
  ASSERT_FALSE(m->keyframe_times_s.empty());
  EXPECT_TRUE(std::is_sorted(m->keyframe_times_s.begin(), m->keyframe_times_s.end()));
  EXPECT_EQ(m->keyframe_times_s.front(), m->start_time_s);
  EXPECT_EQ(m->sensors.front().id, "TC_214_A");
  EXPECT_EQ(m->sensors.front().unit, "C");
  EXPECT_DOUBLE_EQ(m->sensors.front().position_m[2], 0.3);
}

TEST_F(ServerTest, FrameHasTheRequestedGridAndFiniteTemperatures) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto f = c->GetFrame(Request(600));
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  EXPECT_EQ(f->nx, 32);
  EXPECT_EQ(f->ny, 8);
  EXPECT_EQ(f->nz, 8);
  EXPECT_EQ(f->time_s, 600);
  EXPECT_DOUBLE_EQ(f->spacing_m[0], 853.4 / 31);
  const auto& t = f->fields.at("temperature");
  ASSERT_EQ(t.size(), 32u * 8u * 8u);
  for (float v : t) {
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_GT(v, -20.0f);
    EXPECT_LT(v, 1500.0f);
  }
  // The fire heats the tunnel near it far above the upstream portal.
  EXPECT_GT(*std::max_element(t.begin(), t.end()), 100.0f);
}

TEST_F(ServerTest, RegionLimitsTheGrid) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto r = Request(300);
  r.region_lo_m = std::array<double, 3>{600, -1, 0};
  r.region_hi_m = std::array<double, 3>{640, 1, 7};
  r.nx = 5;
  r.ny = 1;
  r.nz = 8;
  auto f = c->GetFrame(r);
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  EXPECT_EQ(f->origin_m[0], 600);
  EXPECT_EQ(f->spacing_m[0], 10);
  EXPECT_EQ(f->fields.at("temperature").size(), 40u);
}

TEST_F(ServerTest, UnknownExperimentIsAnErrorAndTheConnectionStillWorks) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto m = c->GetMetadata("nope");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(m.status().message(), "no experiment named 'nope'");
  auto list = c->ListExperiments();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  EXPECT_EQ(list->size(), 1u);
}

TEST_F(ServerTest, BadFrameRequestsComeBackAsErrors) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto r = Request(0);
  r.fields = {"temperature", "smoke"};
  auto f = c->GetFrame(r);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.status().message().find("'smoke'"), std::string::npos);
  r = Request(0);
  r.nx = 4000;
  r.ny = 4000;
  EXPECT_EQ(c->GetFrame(r).status().code(), StatusCode::kResourceExhausted);
  r = Request(0);
  r.region_lo_m = std::array<double, 3>{0, 0, 0};
  EXPECT_EQ(c->GetFrame(r).status().code(), StatusCode::kInvalidArgument);  // refused by the client
  EXPECT_TRUE(c->ListExperiments().ok());
}

TEST_F(ServerTest, ClientsInParallelAllGetTheirFrames) {
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      auto c = client::Client::Connect("127.0.0.1", server_->port());
      if (!c.ok()) return;
      for (int k = 0; k < 5; ++k) {
        if ((*c)->GetFrame(Request(100.0 * i + 10.0 * k)).ok()) ++ok;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok.load(), 20);
}

TEST_F(ServerTest, LogsOneStructuredLinePerRequest) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->GetFrame(Request(60)).ok());
  ASSERT_FALSE(c->GetMetadata("nope").ok());
  const auto logs = server_->logs();
  ASSERT_EQ(logs.size(), 3u);  // hello, get_frame, get_metadata
  EXPECT_NE(logs[0].find("kind=hello"), std::string::npos) << logs[0];
  EXPECT_EQ(logs[1].rfind("ts=", 0), 0u) << logs[1];
  EXPECT_NE(logs[1].find(" client=127.0.0.1:"), std::string::npos) << logs[1];
  EXPECT_NE(logs[1].find(" kind=get_frame experiment=memorial-615b duration_ms="), std::string::npos) << logs[1];
  EXPECT_NE(logs[1].find(" outcome=ok"), std::string::npos) << logs[1];
  EXPECT_NE(logs[2].find("experiment=nope"), std::string::npos) << logs[2];
  EXPECT_NE(logs[2].find("outcome=not_found"), std::string::npos) << logs[2];
}

TEST_F(ServerTest, ShutdownWithAConnectedClientIsPromptAndTheClientSeesUnavailable) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->ListExperiments().ok());
  const auto start = Clock::now();
  server_->server().Shutdown();
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(3));
  auto list = c->ListExperiments();
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.status().code(), StatusCode::kUnavailable);
}

TEST_F(ServerTest, ShutdownLetsAnInFlightReplyFinish) {
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  auto big = Request(900);
  big.nx = 400;
  big.ny = 100;
  big.nz = 100;  // 4,000,000 cells: long enough to be computing when the shutdown starts
  Result<client::Frame> frame = Status::Internal("not run");
  std::thread request([&] { frame = c->GetFrame(big); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  server_->server().Shutdown();
  request.join();
  ASSERT_TRUE(frame.ok()) << frame.status().ToString();
  EXPECT_EQ(frame->fields.at("temperature").size(), 4'000'000u);
}

TEST_F(ServerTest, AServerStartedInProcessGetsTheDefaultConnectionLimit) {
  // TestServer leaves max_connections and the budgets unset, as a tool embedding the server would.
  rlimit files{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &files), 0);
  EXPECT_EQ(server_->server().max_connections(), server::MaxConnectionsFor(files.rlim_cur, 2));
  EXPECT_GT(server_->server().max_connections(), 0u);
}

TEST(ServerLimitsTest, TheConnectionLimitKeepsDescriptorsBackAndCountsTwoEach) {
  EXPECT_EQ(server::MaxConnectionsFor(1024, 2), (1024 - 64) / 2);
  EXPECT_EQ(server::MaxConnectionsFor(1024, 1), 1024 - 64);
  EXPECT_EQ(server::MaxConnectionsFor(100, 2), 25);  // under twice the reserve: half of what there is
  EXPECT_EQ(server::MaxConnectionsFor(1, 2), 1);
}

TEST(ServerLimitsTest, UnsetBudgetsGetTheDefaultsAndSetOnesAreKept) {
  net::SessionOptions unset;
  server::ApplyDefaultLimits(unset, 2);
  ASSERT_TRUE(unset.inbound_budget && unset.outbound_budget);
  EXPECT_EQ(unset.inbound_budget->limit(), std::size_t{server::kDefaultMaxBufferedMib} << 20);
  EXPECT_EQ(unset.outbound_budget->limit(), std::size_t{server::kDefaultMaxQueuedMib} << 20);
  net::SessionOptions set;
  set.inbound_budget = std::make_shared<net::ByteBudget>(5, "--max-buffered-mib");
  set.max_connections = 7;
  server::ApplyDefaultLimits(set, 2);
  EXPECT_EQ(set.inbound_budget->limit(), 5u);
  EXPECT_EQ(set.max_connections, 7u);
}

TEST(ClientTest, ConnectingToAClosedPortIsUnavailable) {
  std::uint16_t port = 0;
  {
    std::string error;
    auto s = TestServer::Start(&error);
    ASSERT_NE(s, nullptr) << error;
    port = s->port();
  }  // shut down: nothing listens there now
  auto c = client::Client::Connect("127.0.0.1", port, std::chrono::milliseconds(500));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().code(), StatusCode::kUnavailable);
}

}  // namespace
}  // namespace ts::testing
