// The metrics of a real server (ts::server::Server, as main starts it, on 127.0.0.1:0) after a
// known set of requests through the client library: ServerStatusReply's request counts and facts,
// and Server::MetricsText with the same numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "ts/client/client.h"
#include "ts/import/bundle.h"
#include "ts/server/server.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

class ServerMetricsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto db = dir_.path() / "experiments.db";
    {
      // The sample stored before the server starts: the count it reports comes from its own start.
      auto experiment = import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / "memorial-615b");
      ASSERT_TRUE(experiment.ok()) << experiment.status().ToString();
      auto store = store::ExperimentStore::Open(db);
      ASSERT_TRUE(store.ok()) << store.status().ToString();
      ASSERT_TRUE((*store)->Import(*experiment).ok());
    }
    server::ServerConfig config;
    config.db_file = db;
    config.port = 0;
    config.worker_threads = 2;
    auto started = server::Server::Start(std::move(config));
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    server_ = std::move(started).value();
    auto connected = client::Client::Connect("127.0.0.1", server_->port());
    ASSERT_TRUE(connected.ok()) << connected.status().ToString();
    client_ = std::move(connected).value();
  }

  // Three lists and one request for an experiment that is not there.
  void AskKnownRequests() {
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(client_->ListExperiments().ok());
    auto refused = client_->GetMetadata("no-such-experiment");
    ASSERT_FALSE(refused.ok());
    ASSERT_EQ(refused.status().code(), StatusCode::kNotFound);
  }

  TempDir dir_{"server-metrics"};
  std::unique_ptr<server::Server> server_;
  std::unique_ptr<client::Client> client_;
};

TEST_F(ServerMetricsTest, StatusCountsTheRequestsAnsweredByKindAndOutcome) {
  AskKnownRequests();
  auto status = client_->GetServerStatus();
  ASSERT_TRUE(status.ok()) << status.status().ToString();
  std::map<std::pair<std::string, std::string>, std::uint64_t> counts;
  for (const client::RequestCount& c : status->requests) {
    counts[{c.kind, c.outcome}] = c.count;
    EXPECT_GE(c.total_ms, 0) << c.kind;
  }
  // This status request itself is counted once answered, so it is not in its own reply.
  const std::map<std::pair<std::string, std::string>, std::uint64_t> want = {
      {{"get_metadata", "not_found"}, 1}, {{"hello", "ok"}, 1}, {{"list_experiments", "ok"}, 3}};
  EXPECT_EQ(counts, want);
  EXPECT_EQ(status->experiments, 1);
  EXPECT_EQ(status->live_experiments, 0u);
  EXPECT_EQ(status->connections, 1);
  EXPECT_EQ(status->scenes, 0u);
  EXPECT_EQ(status->frame_cache_lookups, 0u);
  EXPECT_EQ(status->frame_cache_bytes, 0u);
  EXPECT_GT(status->resident_bytes, std::uint64_t{1} << 20);
}

TEST_F(ServerMetricsTest, MetricsTextHasTheSameSeriesAsTheStatus) {
  AskKnownRequests();
  const std::string text = server_->MetricsText();
  for (const std::string& series : {
           "tunnelsight_build_info{version=\"" + client_->server_version() + "\"} 1\n",
           std::string("tunnelsight_connections 1\n"),
           std::string("tunnelsight_experiments 1\n"),  // the sample
           std::string("tunnelsight_live_experiments 0\n"),
           std::string("tunnelsight_requests_total{kind=\"list_experiments\",outcome=\"ok\"} 3\n"),
           std::string("tunnelsight_requests_total{kind=\"get_metadata\",outcome=\"not_found\"} 1\n"),
           std::string("tunnelsight_request_duration_seconds_bucket{kind=\"list_experiments\",le=\"+Inf\"} 3\n"),
           std::string("tunnelsight_request_duration_seconds_count{kind=\"get_metadata\"} 1\n"),
           std::string("# TYPE tunnelsight_request_duration_seconds histogram\n"),
       }) {
    EXPECT_NE(text.find(series), std::string::npos) << series << "in:\n" << text;
  }
  EXPECT_EQ(text.find("kind=\"server_status\""), std::string::npos);  // nobody asked for one
}

}  // namespace
}  // namespace ts::testing
