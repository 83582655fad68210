// The live experiments' feeders against a real tunnelsight-server started with --tokens: a replay
// closed at the end equals an import of the same bundle value by value; `ingest --follow` follows a
// file that grows while it runs (and `list`, `info` and `probe` say the experiment is live); a
// feeder killed with SIGKILL and started again, or a server killed under a running feeder, leaves
// the store with exactly the file's rows, no gap and no duplicate; a feeder without a token is refused and nothing
// changes; a bad value stops the feeder naming the file, line and column.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "cli_process.h"
#include "ts/client/client.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kWriteToken = "write-token-0123456789abcdef";
const std::string kReadToken = "read-token-0123456789abcdef";

std::string Bundle(const std::string& name) {
  return name == "linear-tunnel" ? std::string(TS_TEST_DATA_DIR) + "/linear-tunnel"
                                 : std::string(TS_SAMPLES_DIR) + "/" + name;
}

// A readings.csv row of the linear tunnel's nine sensors at time t (any numbers do).
std::string LinearRow(double t) {
  std::string row = std::to_string(t);
  for (int i = 0; i < 9; ++i) row += "," + std::to_string(20 + i + 0.1 * t);
  return row + "\n";
}

std::string LinearHeader() {
  return "time_s,TC_10_1,TC_10_3,TC_10_5,TC_40_1,TC_40_3,TC_40_5,TC_70_1,TC_70_3,TC_70_5\n";
}

void Append(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::app);
  out << text << std::flush;
}

// Two bit patterns equal (NaN equals NaN).
bool SameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) return false;
  }
  return true;
}

class LiveCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("TUNNELSIGHT_TOKEN");
    db_ = (dir_.path() / "experiments.db").string();
    ASSERT_EQ(RunCli({"--db", db_, "list"}, dir_.path()).exit_code, 0);
    tokens_ = dir_.path() / "tokens";
    WriteAll(tokens_, kReadToken + " read\n" + kWriteToken + " write\n");
    ASSERT_EQ(::chmod(tokens_.c_str(), 0600), 0);
    auto server = StartServer(TS_SERVER_BIN, {"--db", db_, "--threads", "2", "--tokens", tokens_.string()},
                              dir_.path() / "server-err");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::make_unique<ServerChild>(std::move(*server));
  }

  CliOutcome Remote(std::vector<std::string> args, const std::string& token = kWriteToken) {
    std::vector<std::string> full = {"--server", server_->Address()};
    if (!token.empty()) full.insert(full.end(), {"--token", token});
    full.insert(full.end(), args.begin(), args.end());
    return RunCli(full, scratch_.path());
  }

  // A CLI child that runs while the test goes on; its stdout read through ReadLine.
  std::unique_ptr<ChildProcess> StartCli(std::vector<std::string> args, const std::string& stderr_name) {
    std::vector<std::string> argv = {TS_CLI_BIN, "--server", server_->Address(), "--token", kWriteToken};
    argv.insert(argv.end(), args.begin(), args.end());
    auto child = ChildProcess::Start(
        argv, SpawnOptions{ChildProcess::Environment({"TUNNELSIGHT_TOKEN"}), dir_.path() / stderr_name});
    EXPECT_TRUE(child.ok()) << child.status().ToString();
    return child.ok() ? std::move(child).value() : nullptr;
  }

  std::unique_ptr<client::Client> Client() {
    auto c = client::Client::Connect("127.0.0.1", server_->port);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    return c.ok() ? std::move(c).value() : nullptr;
  }

  // Waits until the server has stored `rows` reading rows of `experiment` (up to 20 s).
  bool WaitForRows(const std::string& experiment, std::int64_t rows) {
    auto c = Client();
    for (int i = 0; i < 400 && c; ++i) {
      auto m = c->GetMetadata(experiment);
      if (m.ok() && m->live && m->live->readings_rows >= rows) return true;
      std::this_thread::sleep_for(milliseconds(50));
    }
    return false;
  }

  // Every sensor's series and the metadata of `a` equal those of `b`, bit for bit.
  void ExpectSameData(const std::string& a, const std::string& b) {
    auto c = Client();
    ASSERT_TRUE(c);
    auto ma = c->GetMetadata(a);
    auto mb = c->GetMetadata(b);
    ASSERT_TRUE(ma.ok()) << ma.status().ToString();
    ASSERT_TRUE(mb.ok()) << mb.status().ToString();
    EXPECT_FALSE(ma->live.has_value());
    EXPECT_EQ(ma->start_time_s, mb->start_time_s);
    EXPECT_EQ(ma->end_time_s, mb->end_time_s);
    EXPECT_EQ(ma->ignition_s, mb->ignition_s);
    EXPECT_EQ(ma->keyframe_times_s, mb->keyframe_times_s);
    EXPECT_EQ(ma->signals, mb->signals);
    EXPECT_EQ(ma->hrr_times_s, mb->hrr_times_s);
    EXPECT_TRUE(SameFloats(ma->hrr_kw, mb->hrr_kw));
    ASSERT_EQ(ma->sensors.size(), mb->sensors.size());
    for (std::size_t i = 0; i < ma->sensors.size(); ++i) {
      const auto& sa = ma->sensors[i];
      EXPECT_EQ(sa.id, mb->sensors[i].id);
      EXPECT_EQ(sa.sample_count, mb->sensors[i].sample_count) << sa.id;
      EXPECT_EQ(sa.missing_count, mb->sensors[i].missing_count) << sa.id;
      auto xa = c->GetSensorSeries(a, sa.id);
      auto xb = c->GetSensorSeries(b, sa.id);
      ASSERT_TRUE(xa.ok() && xb.ok()) << sa.id;
      EXPECT_EQ(xa->times_s, xb->times_s) << sa.id;
      EXPECT_TRUE(SameFloats(xa->values, xb->values)) << sa.id;
    }
  }

  TempDir dir_{"live-cli"};
  TempDir scratch_{"live-cli-run"};
  std::string db_;
  fs::path tokens_;
  std::unique_ptr<ServerChild> server_;
};

TEST_F(LiveCliTest, ReplayOfTheLinearTunnelClosedEqualsItsImport) {
  const CliOutcome replay =
      Remote({"replay", Bundle("linear-tunnel"), "--speed", "1000", "--name", "linear-live", "--batch-rows", "1"});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.out.find("created live experiment linear-live: 9 sensors, 0 signals"), std::string::npos)
      << replay.out;
  EXPECT_NE(replay.out.find("closed linear-live: 4 reading rows, 0 signal rows, t = 0.0 .. 30.0 s"), std::string::npos)
      << replay.out;
  ASSERT_EQ(Remote({"import", Bundle("linear-tunnel")}).exit_code, 0);
  ExpectSameData("linear-live", "linear-tunnel");
  // What the CLI prints of both is the same but for the name.
  const CliOutcome live_info = Remote({"info", "linear-live", "--json"});
  const CliOutcome imported_info = Remote({"info", "linear-tunnel", "--json"});
  ASSERT_EQ(live_info.exit_code, 0) << live_info.err;
  EXPECT_EQ(live_info.out.substr(live_info.out.find("\"title\"")),
            imported_info.out.substr(imported_info.out.find("\"title\"")));
  const CliOutcome list = Remote({"list", "--json"});
  EXPECT_EQ(list.out.find("\"live\":true"), std::string::npos) << list.out;
}

TEST_F(LiveCliTest, ReplayOfTheMemorialTestWithSignalsEqualsItsImport) {
  const CliOutcome replay = Remote({"replay", Bundle("memorial-615b"), "--speed", "100000", "--name", "memorial-live"});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.out.find("214 sensors, 12 signals"), std::string::npos) << replay.out;
  ASSERT_EQ(Remote({"import", Bundle("memorial-615b")}).exit_code, 0);
  ExpectSameData("memorial-live", "memorial-615b");
}

TEST_F(LiveCliTest, IngestOfReadingsAndSignalsToTheirEndEqualsTheImport) {
  ASSERT_EQ(Remote({"live-create", Bundle("memorial-615b"), "--name", "memorial-ingest"}).exit_code, 0);
  const CliOutcome r =
      Remote({"ingest", "memorial-ingest", "--follow", Bundle("memorial-615b") + "/readings.csv", "--signals",
              Bundle("memorial-615b") + "/signals.csv", "--batch-rows", "10", "--close-at-end"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("closed memorial-ingest: 86 reading rows, 86 signal rows, t = 0.0 .. 2507.0 s"),
            std::string::npos)
      << r.out;
  ASSERT_EQ(Remote({"import", Bundle("memorial-615b")}).exit_code, 0);
  ExpectSameData("memorial-ingest", "memorial-615b");
}

TEST_F(LiveCliTest, IngestFollowsAFileThatGrowsWhileItRuns) {
  const CliOutcome created = Remote({"live-create", Bundle("linear-tunnel"), "--name", "grow"});
  ASSERT_EQ(created.exit_code, 0) << created.err;
  EXPECT_EQ(created.out, "created live experiment grow: 9 sensors, 0 signals, rows may arrive 60.0 s late, on " +
                             server_->Address() + "\n");
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader() + LinearRow(0) + LinearRow(1));
  auto feeder =
      StartCli({"ingest", "grow", "--follow", file.string(), "--poll-ms", "20", "--idle-close", "3"}, "ingest-err");
  ASSERT_TRUE(feeder);
  ASSERT_TRUE(WaitForRows("grow", 2)) << ReadAll(dir_.path() / "ingest-err");

  const CliOutcome list = Remote({"list"});
  EXPECT_NE(list.out.find("Linear test tunnel (live)"), std::string::npos) << list.out;
  const CliOutcome info = Remote({"info", "grow"});
  EXPECT_NE(info.out.find("  live         recording: readings up to t = 1.0 s (2 rows)"), std::string::npos)
      << info.out;
  const CliOutcome probe = Remote({"probe", "grow", "--t", "0.5", "--at", "40,0,3"});
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  EXPECT_NE(probe.out.find("live: on the data up to t = 1.0 s (2 rows so far)"), std::string::npos) << probe.out;
  const CliOutcome probe_json = Remote({"probe", "grow", "--t", "0.5", "--at", "40,0,3", "--json"});
  EXPECT_TRUE(probe_json.out.ends_with(",\"live\":{\"until_s\":1,\"rows\":2,\"reaches_s\":0.5}}\n")) << probe_json.out;
  const CliOutcome list_json = Remote({"list", "--json"});
  EXPECT_NE(list_json.out.find("\"live\":true"), std::string::npos) << list_json.out;

  // A row written in two pieces is sent once complete.
  Append(file, LinearRow(2) + "3.0,1,2,3");
  ASSERT_TRUE(WaitForRows("grow", 3));
  Append(file, ",4,5,6,7,8,9\n" + LinearRow(4));
  ASSERT_TRUE(WaitForRows("grow", 5));
  auto code = feeder->Wait(seconds(20));
  ASSERT_TRUE(code.ok());
  EXPECT_EQ(*code, 0) << ReadAll(dir_.path() / "ingest-err");
  EXPECT_NE(feeder->output().find("closed grow: 5 reading rows, 0 signal rows, t = 0.0 .. 4.0 s"), std::string::npos)
      << feeder->output();
  auto c = Client();
  auto series = c->GetSensorSeries("grow", "TC_10_3");
  ASSERT_TRUE(series.ok());
  EXPECT_EQ(series->times_s, (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(series->values[3], 2.0f);
}

TEST_F(LiveCliTest, AFeederKilledAndStartedAgainLeavesNoGapAndNoDuplicate) {
  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "crash"}).exit_code, 0);
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader());
  const int kRows = 300;
  int written = 0;
  auto write_until = [&](int n) {
    for (; written < n; ++written) Append(file, LinearRow(written * 0.5));
  };
  write_until(40);
  auto first =
      StartCli({"ingest", "crash", "--follow", file.string(), "--poll-ms", "10", "--batch-rows", "7"}, "first-err");
  ASSERT_TRUE(first);
  // Killed while the logger goes on writing.
  for (int step = 0; step < 10; ++step) {
    write_until(40 + step * 10);
    std::this_thread::sleep_for(milliseconds(15));
  }
  ASSERT_TRUE(WaitForRows("crash", 40));
  ASSERT_EQ(::kill(first->pid(), SIGKILL), 0);
  ASSERT_TRUE(first->Wait(seconds(5)).ok());
  write_until(200);

  auto second = StartCli(
      {"ingest", "crash", "--follow", file.string(), "--poll-ms", "10", "--batch-rows", "7", "--idle-close", "2"},
      "second-err");
  ASSERT_TRUE(second);
  write_until(kRows);
  auto code = second->Wait(seconds(60));
  ASSERT_TRUE(code.ok());
  EXPECT_EQ(*code, 0) << ReadAll(dir_.path() / "second-err");
  EXPECT_NE(second->output().find("resuming crash: readings stored up to t = "), std::string::npos) << second->output();
  EXPECT_NE(second->output().find("closed crash: " + std::to_string(kRows) + " reading rows"), std::string::npos)
      << second->output();

  auto c = Client();
  auto series = c->GetSensorSeries("crash", "TC_70_5");
  ASSERT_TRUE(series.ok()) << series.status().ToString();
  std::vector<double> expected;
  for (int i = 0; i < kRows; ++i) expected.push_back(std::stod(std::to_string(i * 0.5)));
  EXPECT_EQ(series->times_s, expected);
}

TEST_F(LiveCliTest, AFeederOutlastsAServerKilledWhileItIngests) {
  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "restart"}).exit_code, 0);
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader());
  int written = 0;
  auto write_until = [&](int n) {
    for (; written < n; ++written) Append(file, LinearRow(written));
  };
  write_until(20);
  auto feeder = StartCli(
      {"ingest", "restart", "--follow", file.string(), "--poll-ms", "10", "--batch-rows", "3", "--idle-close", "2"},
      "feeder-err");
  ASSERT_TRUE(feeder);
  const std::uint16_t port = server_->port;
  for (int kill = 1; kill <= 3; ++kill) {
    ASSERT_TRUE(WaitForRows("restart", written - 5)) << ReadAll(dir_.path() / "feeder-err");
    ASSERT_EQ(::kill(server_->process->pid(), SIGKILL), 0);
    ASSERT_TRUE(server_->process->Wait(seconds(5)).ok());
    write_until(20 + kill * 20);  // the logger goes on while the server is down
    std::this_thread::sleep_for(milliseconds(300));
    auto restarted = ChildProcess::Start({TS_SERVER_BIN, "--db", db_, "--threads", "2", "--tokens", tokens_.string(),
                                          "--listen", "127.0.0.1:" + std::to_string(port)},
                                         SpawnOptions{std::nullopt, dir_.path() / "server-err"});
    ASSERT_TRUE(restarted.ok()) << restarted.status().ToString();
    ASSERT_TRUE((*restarted)->WaitForLine("listening on", seconds(10)).ok()) << ReadAll(dir_.path() / "server-err");
    server_->process = std::move(restarted).value();
  }
  write_until(100);
  auto code = feeder->Wait(seconds(60));
  ASSERT_TRUE(code.ok());
  EXPECT_EQ(*code, 0) << ReadAll(dir_.path() / "feeder-err");
  EXPECT_NE(ReadAll(dir_.path() / "feeder-err").find("retrying in"), std::string::npos);
  EXPECT_NE(feeder->output().find("closed restart: 100 reading rows"), std::string::npos) << feeder->output();
  auto c = Client();
  auto series = c->GetSensorSeries("restart", "TC_40_1");
  ASSERT_TRUE(series.ok()) << series.status().ToString();
  std::vector<double> expected;
  for (int i = 0; i < 100; ++i) expected.push_back(i);
  EXPECT_EQ(series->times_s, expected);
}

TEST_F(LiveCliTest, AFeederWithoutATokenIsRefusedAndNothingChanges) {
  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "guarded"}).exit_code, 0);
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader() + LinearRow(0) + LinearRow(1));
  const CliOutcome refused = Remote({"ingest", "guarded", "--follow", file.string(), "--close-at-end"}, "");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("needs a token with role write"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("(give one with --token TOKEN or TUNNELSIGHT_TOKEN)"), std::string::npos) << refused.err;
  const CliOutcome read_only = Remote({"live-create", Bundle("linear-tunnel"), "--name", "other"}, kReadToken);
  EXPECT_EQ(read_only.exit_code, 1);
  auto c = Client();
  auto m = c->GetMetadata("guarded");
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(m->live.has_value());
  EXPECT_EQ(m->live->readings_rows, 0);
  EXPECT_EQ(c->GetMetadata("other").status().code(), StatusCode::kNotFound);
}

TEST_F(LiveCliTest, ABadValueStopsTheFeederNamingTheFileLineAndColumn) {
  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "bad"}).exit_code, 0);
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader() + LinearRow(0) + LinearRow(1) + "2,1,abc,3,4,5,6,7,8,9\n" + LinearRow(3));
  const CliOutcome r = Remote({"ingest", "bad", "--follow", file.string(), "--close-at-end"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tunnelsight: error: " + file.string() + ":4: column TC_10_3: 'abc' is not a number\n");
  // The rows before it are stored, the experiment stays live.
  auto c = Client();
  auto m = c->GetMetadata("bad");
  ASSERT_TRUE(m.ok() && m->live.has_value());
  EXPECT_EQ(m->live->readings_rows, 2);
}

TEST_F(LiveCliTest, ARowThatChangesAStoredOneIsRefusedByTheServerNamingItsLine) {
  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "changed"}).exit_code, 0);
  const fs::path file = dir_.path() / "readings.csv";
  WriteAll(file, LinearHeader() + LinearRow(0) + LinearRow(1));
  ASSERT_EQ(Remote({"ingest", "changed", "--follow", file.string(), "--idle-close", "0"}).exit_code, 0);
  // Closed: a second feeder is told so.
  const CliOutcome closed = Remote({"ingest", "changed", "--follow", file.string(), "--close-at-end"});
  EXPECT_EQ(closed.exit_code, 1);
  EXPECT_NE(closed.err.find("is not live"), std::string::npos) << closed.err;

  ASSERT_EQ(Remote({"live-create", Bundle("linear-tunnel"), "--name", "changed2"}).exit_code, 0);
  const fs::path part = dir_.path() / "part.csv";
  WriteAll(part, LinearHeader() + LinearRow(0) + LinearRow(1));
  auto feeder = StartCli({"ingest", "changed2", "--follow", part.string(), "--poll-ms", "20"}, "part-err");
  ASSERT_TRUE(WaitForRows("changed2", 2));
  ASSERT_EQ(::kill(feeder->pid(), SIGKILL), 0);
  ASSERT_TRUE(feeder->Wait(seconds(5)).ok());
  // The logger's file now says something else at t = 1 (line 3): the resumed feeder sends it again.
  WriteAll(part, LinearHeader() + LinearRow(0) + "1.0,99,99,99,99,99,99,99,99,99\n");
  const CliOutcome r = Remote({"ingest", "changed2", "--follow", part.string(), "--close-at-end"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(part.string() + ":3"), std::string::npos) << r.err;
}

TEST_F(LiveCliTest, LiveCommandsNeedAServer) {
  const CliOutcome r = RunCli({"--db", db_, "replay", Bundle("linear-tunnel")}, scratch_.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'replay' works with a server only (--server HOST:PORT)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ts::testing
