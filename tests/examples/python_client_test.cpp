// The Python example client against a real server on a database the real CLI imported: it lists,
// asks for a dose (the same numbers as the C++ client), reads keyframes in every encoding, and
// reports a server error plainly. Against a server with tokens it feeds a live experiment
// (create-live, append-rows, close-live: what an import of the bundle stores) and has a value that
// is not finite refused with its line and column.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "ts/client/client.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

using Outcome = ProgramRun;

// The number after `"key": ` at its first occurrence; NaN when absent (the script prints json.dumps).
double NumberAfter(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string needle = "\"" + key + "\": ";
  const auto at = json.find(needle, from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + needle.size(), nullptr);
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class PythonClientTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("python-client");
    const auto db = (dir_->path() / "experiments.db").string();
    const auto imported = RunToEnd({TS_CLI_BIN, "--db", db, "import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"},
                                   dir_->path() / "import-stderr");
    ASSERT_EQ(imported.exit_code, 0) << imported.out << imported.err;
    auto server = StartServer(TS_SERVER_BIN, {"--db", db, "--threads", "2"}, dir_->path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = new ServerChild(std::move(*server));
    std::ofstream(dir_->path() / "route.csv") << "x_m,y_m,z_m\n640,0,1.6\n700,0,1.6\n760,0.5,2\n";
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
    delete dir_;
  }
  void SetUp() override {
    if (server_ == nullptr) GTEST_SKIP() << "the server did not start (see the suite's setup)";
  }

  Outcome Python(std::vector<std::string> args) {
    std::vector<std::string> argv{"/usr/bin/python3", TS_PYTHON_CLIENT, "--server",
                                  server_->Address(), "--pb-dir",       TS_PYTHON_PROTO_DIR};
    argv.insert(argv.end(), args.begin(), args.end());
    return RunToEnd(argv, scratch_.path() / "python-stderr");
  }
  static std::string Route() { return (dir_->path() / "route.csv").string(); }

  TempDir scratch_{"python-run"};
  static inline TempDir* dir_ = nullptr;
  static inline ServerChild* server_ = nullptr;
};

TEST_F(PythonClientTest, ListsTheImportedExperiment) {
  const Outcome run = Python({"list"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"name\": \"memorial-615b\""), std::string::npos) << run.out;
  EXPECT_EQ(NumberAfter(run.out, "sensor_count"), 214);
}

TEST_F(PythonClientTest, DoseAlongARouteEqualsTheCppClients) {
  const Outcome run = Python({"dose", "memorial-615b", "--route", Route(), "--speed", "1.2", "--start", "900"});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  auto client = client::Client::Connect("127.0.0.1", server_->port);
  ASSERT_TRUE(client.ok()) << client.status().ToString();
  client::DoseRequest request;
  request.experiment = "memorial-615b";
  request.speed_m_s = 1.2;
  request.start_time_s = 900;
  for (const auto& p : std::vector<std::array<double, 3>>{{640, 0, 1.6}, {700, 0, 1.6}, {760, 0.5, 2}}) {
    client::RouteWaypoint waypoint;
    waypoint.position_m = p;
    request.waypoints.push_back(waypoint);
  }
  auto dose = (*client)->Dose(request);
  ASSERT_TRUE(dose.ok()) << dose.status().ToString();
  EXPECT_GT(dose->totals.fed, 0);
  EXPECT_DOUBLE_EQ(NumberAfter(run.out, "fed"), dose->totals.fed);
  EXPECT_DOUBLE_EQ(NumberAfter(run.out, "heat"), dose->totals.heat);
  EXPECT_EQ(NumberAfter(run.out, "steps"), static_cast<double>(dose->steps.size()));
}

TEST_F(PythonClientTest, TheFrontEqualsTheCppClients) {
  const Outcome run = Python({"front", "memorial-615b", "--level", "50", "--every", "30"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto client = client::Client::Connect("127.0.0.1", server_->port);
  ASSERT_TRUE(client.ok()) << client.status().ToString();
  client::FrontRequest request;
  request.experiment = "memorial-615b";
  request.level = 50;
  request.times.every_s = 30;
  auto front = (*client)->Front(request);
  ASSERT_TRUE(front.ok()) << front.status().ToString();
  ASSERT_TRUE(front->downstream_speed_m_s.has_value());
  EXPECT_DOUBLE_EQ(NumberAfter(run.out, "downstream_speed_m_s"), *front->downstream_speed_m_s);
  EXPECT_EQ(NumberAfter(run.out, "times"), static_cast<double>(front->times_s.size()));
}

TEST_F(PythonClientTest, AHistoryEqualsTheCppClients) {
  const Outcome run = Python({"history", "memorial-615b", "--at", "616,0,7", "--every", "500"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto client = client::Client::Connect("127.0.0.1", server_->port);
  ASSERT_TRUE(client.ok()) << client.status().ToString();
  client::HistoryRequest request;
  request.experiment = "memorial-615b";
  request.points = {{616, 0, 7}};
  request.times.every_s = 500;
  auto history = (*client)->History(request);
  ASSERT_TRUE(history.ok()) << history.status().ToString();
  EXPECT_EQ(history->times_s.size(), 6u);  // 0, 500, ... 2500
  EXPECT_NE(run.out.find("\"unit\": \"C\""), std::string::npos) << run.out;
}

TEST_F(PythonClientTest, ReadsKeyframesInEveryEncoding) {
  double float_max = 0;
  for (const std::string encoding : {"float32", "quant16", "quant8"}) {
    const Outcome run = Python({"keyframes", "memorial-615b", "--encoding", encoding, "--time", "900", "--count", "2",
                                "--nx", "40", "--ny", "4", "--nz", "6"});
    ASSERT_EQ(run.exit_code, 0) << encoding << ": " << run.err;
    EXPECT_EQ(Count(run.out, "\"time_s\""), 2u) << run.out;
    EXPECT_EQ(NumberAfter(run.out, "count"), 40 * 4 * 6) << run.out;
    const double bytes_per_point = encoding == "float32" ? 4 : encoding == "quant16" ? 2 : 1;
    EXPECT_EQ(NumberAfter(run.out, "bytes"), 40 * 4 * 6 * bytes_per_point);
    const double max = NumberAfter(run.out, "max");
    const double error = NumberAfter(run.out, "max_abs_error");
    if (encoding == "float32") {
      float_max = max;
      EXPECT_EQ(error, 0);
      EXPECT_GT(max, 20);  // a fire is burning at t = 900 s
    } else {
      EXPECT_GT(error, 0);
      EXPECT_LE(std::abs(max - float_max), error * 1.0001 + 1e-9) << encoding;
    }
  }
}

TEST_F(PythonClientTest, ACrossSectionCostsLessThanTheVolume) {
  const Outcome volume = Python({"keyframes", "memorial-615b", "--count", "1", "--nx", "40", "--ny", "8", "--nz", "8"});
  const Outcome section = Python(
      {"keyframes", "memorial-615b", "--count", "1", "--nx", "40", "--ny", "8", "--nz", "8", "--section-x", "620"});
  ASSERT_EQ(volume.exit_code, 0) << volume.err;
  ASSERT_EQ(section.exit_code, 0) << section.err;
  EXPECT_EQ(NumberAfter(volume.out, "bytes"), 40 * 8 * 8 * 4);
  EXPECT_EQ(NumberAfter(section.out, "bytes"), 8 * 8 * 4);
}

TEST_F(PythonClientTest, ReportsAServerErrorWithItsCodeAndField) {
  const Outcome run = Python({"dose", "no-such-experiment", "--route", Route(), "--speed", "1"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("NOT_FOUND (experiment)"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");
}

class PythonLiveClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto db = (dir_.path() / "experiments.db").string();
    const auto created = RunToEnd({TS_CLI_BIN, "--db", db, "list"}, dir_.path() / "list-stderr");
    ASSERT_EQ(created.exit_code, 0) << created.err;
    const auto tokens = dir_.path() / "tokens";
    std::ofstream(tokens) << kToken << " write\n";
    ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
    auto server = StartServer(TS_SERVER_BIN, {"--db", db, "--threads", "2", "--tokens", tokens.string()},
                              dir_.path() / "server-stderr");
    ASSERT_TRUE(server.ok()) << server.status().ToString();
    server_ = std::make_unique<ServerChild>(std::move(*server));
  }

  Outcome Python(std::vector<std::string> args) {
    std::vector<std::string> argv{"/usr/bin/python3", TS_PYTHON_CLIENT, "--server", server_->Address(),
                                  "--token",          kToken,           "--pb-dir", TS_PYTHON_PROTO_DIR};
    argv.insert(argv.end(), args.begin(), args.end());
    return RunToEnd(argv, dir_.path() / "python-stderr");
  }
  static std::string Linear() { return std::string(TS_TEST_DATA_DIR) + "/linear-tunnel"; }

  static inline const std::string kToken = "write-token-0123456789abcdef";
  TempDir dir_{"python-live"};
  std::unique_ptr<ServerChild> server_;
};

TEST_F(PythonLiveClientTest, FeedsALiveExperimentThatClosesIntoWhatAnImportStores) {
  const Outcome created = Python({"create-live", Linear(), "--name", "py-live"});
  ASSERT_EQ(created.exit_code, 0) << created.err;
  EXPECT_EQ(NumberAfter(created.out, "sensor_count"), 9);
  const Outcome appended = Python({"append-rows", "py-live", "--csv", Linear() + "/readings.csv", "--batch-rows", "3"});
  ASSERT_EQ(appended.exit_code, 0) << appended.err;
  EXPECT_EQ(NumberAfter(appended.out, "appended"), 4);
  EXPECT_EQ(NumberAfter(appended.out, "batches"), 2);
  EXPECT_EQ(NumberAfter(appended.out, "until_s"), 30);
  // Sent again, the rows are duplicates: nothing is stored twice.
  const Outcome again = Python({"append-rows", "py-live", "--csv", Linear() + "/readings.csv"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(NumberAfter(again.out, "appended"), 0);
  EXPECT_EQ(NumberAfter(again.out, "duplicates"), 4);
  const Outcome listed = Python({"list"});
  EXPECT_NE(listed.out.find("\"live\": true"), std::string::npos) << listed.out;
  const Outcome closed = Python({"close-live", "py-live"});
  ASSERT_EQ(closed.exit_code, 0) << closed.err;
  EXPECT_EQ(NumberAfter(closed.out, "reading_rows"), 4);
  EXPECT_EQ(NumberAfter(closed.out, "end_time_s"), 30);

  auto client = client::Client::Connect("127.0.0.1", server_->port);
  ASSERT_TRUE(client.ok()) << client.status().ToString();
  auto series = (*client)->GetSensorSeries("py-live", "TC_40_3");
  ASSERT_TRUE(series.ok()) << series.status().ToString();
  EXPECT_EQ(series->times_s, (std::vector<double>{0, 10, 20, 30}));
  EXPECT_EQ(series->values, (std::vector<float>{70, 71, 72, 73}));
}

TEST_F(PythonLiveClientTest, AValueThatIsNotFiniteIsRefusedWithItsLineAndColumn) {
  ASSERT_EQ(Python({"create-live", Linear(), "--name", "py-bad"}).exit_code, 0);
  const auto csv = dir_.path() / "rows.csv";
  std::ofstream(csv) << "time_s,TC_10_1,TC_10_3\n0,1,2\n1,3,inf\n";
  const Outcome r = Python({"append-rows", "py-bad", "--csv", csv.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("rows.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("TC_10_3"), std::string::npos) << r.err;
  auto client = client::Client::Connect("127.0.0.1", server_->port);
  ASSERT_TRUE(client.ok());
  auto m = (*client)->GetMetadata("py-bad");
  ASSERT_TRUE(m.ok() && m->live.has_value());
  EXPECT_EQ(m->live->readings_rows, 0);  // all or nothing: row 2 is kept out too
}

}  // namespace
}  // namespace ts::testing
