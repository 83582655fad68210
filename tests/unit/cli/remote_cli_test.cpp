// Remote mode against a real tunnelsight-server: for every reading command the output with
// --server is byte for byte the output with --db on the same database, as text and as --json.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <memory>

#include "cli_process.h"
#include "ts/testing/certificate.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

// Where two outputs first differ, for a readable failure on outputs of many kilobytes.
std::string FirstDifference(const std::string& a, const std::string& b) {
  const auto diff = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  const auto at = static_cast<std::size_t>(diff.first - a.begin());
  const std::size_t from = at < 40 ? 0 : at - 40;
  return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + ", first difference at byte " +
         std::to_string(at) + ":\n  local:  " + a.substr(from, 120) + "\n  remote: " + b.substr(from, 120);
}

class RemoteCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("remote-cli");
    db_ = new std::string((dir_->path() / "experiments.db").string());
    const auto imported =
        RunCli({"--db", *db_, "import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}, dir_->path());
    ASSERT_EQ(imported.exit_code, 0) << imported.err;
    const fs::path fds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";
    const auto fds_imported = RunCli({"--db", *db_, "import", "--fds", (fds / "model_tunnel.fds").string(),
                                      (fds / "model_tunnel_devc.csv").string(), "--name", "fds-case"},
                                     dir_->path());
    ASSERT_EQ(fds_imported.exit_code, 0) << fds_imported.err;
    auto server = StartServer(TS_SERVER_BIN, {"--db", *db_, "--threads", "2"}, dir_->path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = new ServerChild(std::move(*server));
    address_ = new std::string(server_->Address());
    std::ofstream(dir_->path() / "route.csv") << "x_m,y_m,z_m\n640,0,1.6\n700,0,1.6\n760,0.5,2\n";
  }
  static void TearDownTestSuite() {
    delete server_;
    delete address_;
    delete db_;
    delete dir_;
  }

  void SetUp() override {
    if (server_ == nullptr) GTEST_SKIP() << "the server did not start (see the suite's setup)";
  }

  static std::vector<std::string> With(std::vector<std::string> mode, const std::vector<std::string>& args) {
    mode.insert(mode.end(), args.begin(), args.end());
    return mode;
  }
  CliOutcome Local(const std::vector<std::string>& args) { return RunCli(With({"--db", *db_}, args), scratch_.path()); }
  CliOutcome Remote(const std::vector<std::string>& args) {
    return RunCli(With({"--server", *address_}, args), scratch_.path());
  }
  static std::string Route() { return (dir_->path() / "route.csv").string(); }

  // Both modes succeed and print the same bytes, with and without --json.
  void ExpectSame(const std::vector<std::string>& args) {
    for (bool json : {false, true}) {
      std::vector<std::string> a = args;
      if (json) a.push_back("--json");
      const CliOutcome local = Local(a);
      const CliOutcome remote = Remote(a);
      ASSERT_EQ(local.exit_code, 0) << local.err;
      ASSERT_EQ(remote.exit_code, 0) << remote.err;
      EXPECT_GT(local.out.size(), 20u);
      EXPECT_TRUE(local.out == remote.out)
          << args[0] << (json ? " --json: " : ": ") << FirstDifference(local.out, remote.out);
      EXPECT_EQ(remote.err, "");
    }
  }

  static TempDir* dir_;
  static std::string* db_;
  static std::string* address_;
  static ServerChild* server_;
  TempDir scratch_{"remote-cli-run"};
};

TempDir* RemoteCliTest::dir_ = nullptr;
std::string* RemoteCliTest::db_ = nullptr;
std::string* RemoteCliTest::address_ = nullptr;
ServerChild* RemoteCliTest::server_ = nullptr;

TEST_F(RemoteCliTest, ListIsTheSameInBothModes) { ExpectSame({"list"}); }

TEST_F(RemoteCliTest, InfoIsTheSameInBothModes) {
  ExpectSame({"info", "memorial-615b"});
  ExpectSame({"info", "memorial-615b", "--json"});
}

TEST_F(RemoteCliTest, ProbeIsTheSameInBothModes) {
  ExpectSame({"probe", "memorial-615b", "--t", "1200", "--at", "620,0,6;100,0,1.6;700,-2,3", "--fields",
              "temperature,co,co2,o2,visibility,extinction,optical_density"});
  ExpectSame({"probe", "memorial-615b", "--t", "977.5", "--at", "660,0,5", "--method", "rbf"});
  ExpectSame({"probe", "memorial-615b", "--t", "1200", "--at", "650,0,1.6;700,0,3", "--fields",
              "co,co_error,temperature_error,visibility_error", "--json"});
}

TEST_F(RemoteCliTest, VisibilityIsTheSameInBothModes) {
  ExpectSame({"visibility", "memorial-615b", "--t", "1200", "--from", "700,0,1.6", "--dir", "-1,0,0"});
  ExpectSame({"visibility", "memorial-615b", "--t", "900", "--from", "650,1,2", "--dir", "1,0.2,0", "--step", "0.1",
              "--method", "idw"});
}

TEST_F(RemoteCliTest, DoseIsTheSameInBothModes) {
  ExpectSame({"dose", "memorial-615b", "--route", Route(), "--speed", "1.2", "--start", "900"});
  ExpectSame({"dose", "memorial-615b", "--route", Route(), "--speed", "0.8", "--mode", "fds", "--activity", "heavy"});
  ExpectSame({"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "700", "--rule", "seed-samples"});
  ExpectSame({"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "700", "--band", "2", "--json"});
}

TEST_F(RemoteCliTest, SweepIsTheSameInBothModes) {
  ExpectSame(
      {"sweep", "memorial-615b", "--route", Route(), "--speed", "1", "--from", "0", "--to", "1200", "--every", "150"});
}

TEST_F(RemoteCliTest, SeriesIsTheSameInBothModes) {
  ExpectSame({"series", "memorial-615b", "TC_214_A"});
  ExpectSame({"series", "memorial-615b", "TC_213_H"});
}

TEST_F(RemoteCliTest, HistoryIsTheSameInBothModes) {
  ExpectSame(
      {"history", "memorial-615b", "--at", "616,0,7;300,0,1.8", "--every", "60", "--fields", "temperature,co,fed"});
  ExpectSame(
      {"history", "fds-case", "--at", "1,0,0.2", "--from", "10", "--to", "40", "--every", "5", "--since-ignition"});
}

TEST_F(RemoteCliTest, LineIsTheSameInBothModes) {
  ExpectSame({"line", "memorial-615b", "--from", "0,0,7", "--to", "853.4,0,7", "--n", "50", "--t", "300", "--fields",
              "temperature,visibility"});
  ExpectSame({"line", "fds-case", "--from", "0.1,0,0.2", "--to", "2,0,0.2", "--n", "20", "--t", "30"});
}

TEST_F(RemoteCliTest, FrontIsTheSameInBothModes) {
  ExpectSame({"front", "memorial-615b", "--level", "50", "--every", "30"});
  ExpectSame({"front", "memorial-615b", "--field", "visibility", "--level", "10", "--every", "60", "--csv"});
  ExpectSame({"front", "fds-case", "--level", "40", "--every", "5", "--arrivals"});
}

TEST_F(RemoteCliTest, CompareIsTheSameInBothModes) {
  ExpectSame({"compare", "memorial-615b", "memorial-615b", "--shift", "30", "--sensors", "TC_214_A,TC_305_A"});
  ExpectSame({"compare", "memorial-615b", "memorial-615b", "--quantities", "co", "--csv"});
  ExpectSame({"compare", "fds-case", "fds-case", "--at", "1,0,0.2;2,0,0.25", "--every", "5"});
}

TEST_F(RemoteCliTest, ComparePlotsThePeaksAsAPng) {
  const fs::path png = scratch_.path() / "plots" / "peaks.png";
  const CliOutcome r =
      Remote({"compare", "memorial-615b", "memorial-615b", "--plot", png.string(), "--band-pct", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(png, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, "\x89PNG\r\n\x1a\n");
  EXPECT_GT(fs::file_size(png), 5000u);
  const CliOutcome bad = Local({"compare", "memorial-615b", "memorial-615b", "--band-pct", "120", "--plot", "x.png"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--band-pct"), std::string::npos) << bad.err;
}

TEST_F(RemoteCliTest, SinceIgnitionMovesEveryTimeOption) {
  // The sample's ignition is its first sample (0 s): the same answer either way.
  const CliOutcome plain = Local({"probe", "memorial-615b", "--t", "300", "--at", "620,0,6"});
  const CliOutcome since = Local({"probe", "memorial-615b", "--t", "300", "--at", "620,0,6", "--since-ignition"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out, since.out);
  const CliOutcome history = Remote(
      {"history", "fds-case", "--at", "1,0,0.2", "--from", "10", "--to", "20", "--every", "10", "--since-ignition"});
  ASSERT_EQ(history.exit_code, 0) << history.err;
  EXPECT_EQ(history.out.rfind("time_s,since_ignition_s,temperature_C\n10,10,", 0), 0u) << history.out;
}

TEST_F(RemoteCliTest, AnalysisRefusalsAreOneLineNamingTheOption) {
  const CliOutcome outside = Remote({"history", "memorial-615b", "--at", "5000,0,1"});
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.err.find("point 1 (5000, 0, 1) is outside the tunnel"), std::string::npos) << outside.err;
  const CliOutcome field = Remote({"front", "memorial-615b", "--field", "smoke", "--level", "1"});
  EXPECT_EQ(field.exit_code, 1);
  EXPECT_NE(field.err.find("unknown field 'smoke'"), std::string::npos) << field.err;
  const CliOutcome n = Local({"line", "memorial-615b", "--from", "0,0,1", "--to", "10,0,1", "--n", "1", "--t", "0"});
  EXPECT_EQ(n.exit_code, 1);
  EXPECT_NE(n.err.find("--n"), std::string::npos) << n.err;
}

TEST_F(RemoteCliTest, SeriesPrintsEverySample) {
  const CliOutcome r = Remote({"series", "memorial-615b", "TC_214_A", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"experiment\":\"memorial-615b\",\"id\":\"TC_214_A\",\"kind\":\"thermocouple\"", 0), 0u)
      << r.out.substr(0, 200);
  const CliOutcome text = Remote({"series", "memorial-615b", "TC_214_A"});
  const auto samples = std::stoul(text.out.substr(text.out.find("), ") + 3));
  EXPECT_GT(samples, 10u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.out.begin(), text.out.end(), '\n')), samples + 2);
}

TEST_F(RemoteCliTest, ServerErrorsAreOneLineAndExitOne) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"info", "nope"},
                                             {"series", "memorial-615b", "NOPE"},
                                             {"probe", "memorial-615b", "--t", "10", "--at", "1,0,1;1,0,99"},
                                             {"dose", "nope", "--at", "1,0,1", "--from", "0", "--to", "10"}}) {
    const CliOutcome local = Local(args);
    const CliOutcome remote = Remote(args);
    EXPECT_EQ(remote.exit_code, 1) << args[0];
    EXPECT_EQ(std::count(remote.err.begin(), remote.err.end(), '\n'), 1) << remote.err;
    EXPECT_EQ(remote.err, local.err) << args[0];
    EXPECT_EQ(remote.out, "");
  }
}

TEST_F(RemoteCliTest, AnUnreachableServerIsOneLineAndExitOne) {
  const std::string address = "127.0.0.1:" + std::to_string(UnusedPort());
  for (const char* command : {"list", "info"}) {
    std::vector<std::string> args{"--server", address, command};
    if (std::string(command) == "info") args.push_back("memorial-615b");
    const CliOutcome r = RunCli(args, scratch_.path());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("tunnelsight: error: cannot reach the server at " + address + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

// The server killed between two commands, then started again on the same database and port: the
// command meanwhile says plainly that the server cannot be reached; the next one after the restart
// answers as before, with nothing lost.
TEST_F(RemoteCliTest, AServerThatGoesAwayIsSaidPlainlyAndServesAgainWhenBack) {
  const std::uint16_t port = UnusedPort();
  ASSERT_NE(port, 0);
  const std::string address = "127.0.0.1:" + std::to_string(port);
  // A database of its own: the suite's server holds *db_, and a second server on it is refused.
  const std::string db = (scratch_.path() / "restart.db").string();
  ASSERT_EQ(RunCli({"--db", db, "import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}, scratch_.path()).exit_code,
            0);
  auto start = [&]() -> std::unique_ptr<ChildProcess> {
    auto child = ChildProcess::Start({TS_SERVER_BIN, "--db", db, "--listen", address},
                                     {.env = std::nullopt, .stderr_file = scratch_.path() / "server-stderr.txt"});
    if (!child.ok()) return nullptr;
    if (!(*child)->WaitForLine("listening on", std::chrono::seconds(20)).ok()) return nullptr;
    return std::move(*child);
  };
  auto server = start();
  ASSERT_NE(server, nullptr);
  const std::vector<std::string> info{"--server", address, "info", "memorial-615b", "--json"};
  const CliOutcome before = RunCli(info, scratch_.path());
  ASSERT_EQ(before.exit_code, 0) << before.err;

  ASSERT_EQ(::kill(server->pid(), SIGKILL), 0);
  ASSERT_TRUE(server->Wait(std::chrono::seconds(10)).ok());
  const CliOutcome away = RunCli(info, scratch_.path());
  EXPECT_EQ(away.exit_code, 1);
  EXPECT_EQ(away.err.rfind("tunnelsight: error: cannot reach the server at " + address + ": ", 0), 0u) << away.err;
  EXPECT_EQ(away.out, "");

  server = start();
  ASSERT_NE(server, nullptr);
  const CliOutcome back = RunCli(info, scratch_.path());
  EXPECT_EQ(back.exit_code, 0) << back.err;
  EXPECT_EQ(back.out, before.out);
}

TEST_F(RemoteCliTest, DbAndServerExcludeEachOther) {
  const CliOutcome both = RunCli({"--db", *db_, "--server", *address_, "list"}, scratch_.path());
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--db and --server exclude each other"), std::string::npos) << both.err;
  const CliOutcome neither = RunCli({"list"}, scratch_.path());
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("--db FILE or --server HOST:PORT is required"), std::string::npos) << neither.err;
  EXPECT_EQ(RunCli({"--server", "no-port", "list"}, scratch_.path()).exit_code, 2);
}

TEST_F(RemoteCliTest, ServerWithoutTokensRefusesEveryWrite) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}, {"delete", "memorial-615b"}}) {
    const CliOutcome r = Remote(args);
    EXPECT_EQ(r.exit_code, 1) << args[0];
    EXPECT_NE(r.err.find("needs a token with role write or admin; this connection has role read"), std::string::npos)
        << r.err;
  }
  const CliOutcome with_token = Remote({"--token", "some-token-0123456789abcdef", "delete", "memorial-615b"});
  EXPECT_EQ(with_token.exit_code, 1);
  EXPECT_EQ(with_token.err, "tunnelsight: error: this server accepts no tokens (it was started without --tokens)\n");
  EXPECT_NE(Local({"list", "--json"}).out.find("memorial-615b"), std::string::npos) << "the store is unchanged";
}

TEST_F(RemoteCliTest, ExportNeedsADatabase) {
  const CliOutcome r = Remote({"export", "memorial-615b", scratch_.path().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("works on a database file only"), std::string::npos) << r.err;
}

TEST(RemoteCliTlsTest, ListOverTlsAndAPlainAttemptToldToUseTls) {
  TempDir dir("remote-cli-tls");
  const std::string db = (dir.path() / "experiments.db").string();
  ASSERT_EQ(RunCli({"--db", db, "import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}, dir.path()).exit_code, 0);
  auto cert = MakeCertificate(dir.path(), "server");
  ASSERT_TRUE(cert);
  auto server =
      StartServer(TS_SERVER_BIN, {"--db", db, "--tls-cert", cert->cert.string(), "--tls-key", cert->key.string()},
                  dir.path() / "server-stderr");
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  const auto tls = RunCli({"--server", server->Address(), "--tls-ca", cert->cert.string(), "list"}, dir.path());
  EXPECT_EQ(tls.exit_code, 0) << tls.err;
  EXPECT_NE(tls.out.find("memorial-615b"), std::string::npos) << tls.out;
  const auto plain = RunCli({"--server", server->Address(), "list"}, dir.path());
  EXPECT_EQ(plain.exit_code, 1);
  EXPECT_NE(plain.err.find("this server speaks TLS"), std::string::npos) << plain.err;
}

}  // namespace
}  // namespace ts::testing
