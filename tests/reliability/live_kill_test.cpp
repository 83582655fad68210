// Live ingestion under faults (issue 19): the real `tunnelsight ingest --follow` tailing a CSV that a
// logger (a thread here) keeps writing, into the real tunnelsight-server, and
//   - the server killed with SIGKILL 20 times during ingestion and started again on its file: after
//     every kill the stored rows are exactly the first K rows of the file (each whole, value for
//     value: nothing half-written, no gap, no duplicate), K never falls, and every row the feeder
//     had reported stored before the kill is among them;
//   - the feeder killed with SIGKILL 20 times and started again: the same, and it resumes from what
//     the server stored;
//   - a feeder without a token refused, and nothing changed.
// In the end the feeder catches up, the experiment is closed, and it equals the import of a bundle
// made of the same files, sample for sample. The kill moments are a fixed schedule (no seed).
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/same_experiment.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kToken = "live-kill-write-token-0123456789";
constexpr const char* kName = "live-kill";
constexpr int kKills = 20;
constexpr double kRowStepS = 0.5;  // experiment time between rows

// The logger: appends one row of the linear field every `period` to readings.csv, whole lines only
// (a line is written and flushed at once, as a logger does).
class Logger {
 public:
  Logger(fs::path file, std::vector<std::array<double, 3>> positions, std::string header)
      : file_(std::move(file)), positions_(std::move(positions)) {
    std::ofstream(file_) << header << "\n";
  }
  ~Logger() { Stop(); }
  void Start(std::chrono::milliseconds period) {
    thread_ = std::thread([this, period] {
      while (!stop_) {
        Write();
        std::this_thread::sleep_for(period);
      }
    });
  }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  int rows() const { return rows_; }

 private:
  void Write() {
    const double t = kRowStepS * rows_;
    std::string line = std::to_string(t);
    for (const auto& p : positions_) {
      char cell[32];
      std::snprintf(cell, sizeof cell, ",%.2f", 20 + 0.5 * p[0] + 10 * p[2] + 0.1 * t);
      line += cell;
    }
    std::ofstream out(file_, std::ios::app);
    out << line << "\n";
    out.flush();
    ++rows_;
  }

  fs::path file_;
  std::vector<std::array<double, 3>> positions_;
  std::atomic<bool> stop_{false};
  std::atomic<int> rows_{0};
  std::thread thread_;
};

class LiveKillTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path source = fs::path(TS_TEST_DATA_DIR) / "linear-tunnel";
    bundle_ = dir_.path() / "bundle";
    fs::create_directories(bundle_);
    std::string toml = ReadAll(source / "experiment.toml");
    toml.replace(toml.find("name = \"linear-tunnel\""), 22, std::string("name = \"") + kName + "\"");
    WriteAll(bundle_ / "experiment.toml", toml);
    fs::copy_file(source / "sensors.csv", bundle_ / "sensors.csv");
    const std::string readings = ReadAll(source / "readings.csv");
    header_ = readings.substr(0, readings.find('\n'));
    auto sample = import::ReadBundle(source);
    ASSERT_TRUE(sample.ok()) << sample.status().ToString();
    for (const core::Sensor& s : sample->sensors) positions_.push_back({s.position.x, s.position.y, s.position.z});
    WriteAll(dir_.path() / "tokens", std::string(kToken) + " write\n");
    fs::permissions(dir_.path() / "tokens", fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    db_ = dir_.path() / "live.db";
    port_ = UnusedPort();
    ASSERT_NE(port_, 0);
    StartServerChild();
    auto created = RunToEnd({TS_CLI_BIN, "--server", Address(), "--token", kToken, "live-create", bundle_.string()},
                            dir_.path() / "create.err");
    ASSERT_EQ(created.exit_code, 0) << created.out << created.err;
  }

  std::string Address() const { return "127.0.0.1:" + std::to_string(port_); }

  void StartServerChild() {
    SpawnOptions options;
    options.stderr_file = dir_.path() / ("server-" + std::to_string(starts_++) + ".log");
    auto child = ChildProcess::Start({TS_SERVER_BIN, "--db", db_.string(), "--create-db", "--tokens",
                                      (dir_.path() / "tokens").string(), "--listen", Address()},
                                     options);
    ASSERT_TRUE(child.ok()) << child.status().ToString();
    server_ = std::move(child).value();
    auto line = server_->WaitForLine("listening on", 10s);
    ASSERT_TRUE(line.ok()) << line.status().ToString() << ReadAll(options.stderr_file);
  }

  std::unique_ptr<ChildProcess> StartFeeder(const std::string& token = kToken) {
    std::vector<std::string> argv = {TS_CLI_BIN, "--server", Address()};
    if (!token.empty()) argv.insert(argv.end(), {"--token", token});
    argv.insert(argv.end(), {"ingest", kName, "--follow", (dir_.path() / "readings.csv").string(), "--poll-ms", "50",
                             "--batch-rows", "7"});
    SpawnOptions options;
    options.stderr_file = dir_.path() / ("feeder-" + std::to_string(feeders_++) + ".err");
    auto child = ChildProcess::Start(argv, options);
    EXPECT_TRUE(child.ok()) << child.status().ToString();
    return child.ok() ? std::move(child).value() : nullptr;
  }

  // The rows stored now (read from the file beside the server, as another process may), and
  // whether they are exactly the first rows of readings.csv, each whole.
  struct Stored {
    std::size_t rows = 0;
    std::string problem;  // empty: the first `rows` rows of the file, value for value
  };
  Stored ReadStored() {
    Stored out;
    auto store = store::ExperimentStore::Open(db_);
    if (!store.ok()) return {0, store.status().ToString()};
    auto loaded = (*store)->Load(kName);
    if (!loaded.ok()) return {0, loaded.status().ToString()};
    const auto& times = loaded->sensors[0].series.times_s;
    out.rows = times.size();
    for (std::size_t r = 0; r < times.size(); ++r) {
      const double want_t = std::stod(std::to_string(kRowStepS * static_cast<double>(r)));
      if (times[r] != want_t) {
        out.problem = "row " + std::to_string(r) + " is at t = " + std::to_string(times[r]) + ", not " +
                      std::to_string(want_t) + " (a gap or a duplicate)";
        return out;
      }
      for (std::size_t s = 0; s < positions_.size(); ++s) {
        const auto& p = positions_[s];
        char cell[32];
        std::snprintf(cell, sizeof cell, "%.2f", 20 + 0.5 * p[0] + 10 * p[2] + 0.1 * want_t);
        if (loaded->sensors[s].series.values[r] != std::stof(cell)) {
          out.problem = "row " + std::to_string(r) + " sensor " + loaded->sensors[s].id + " holds " +
                        std::to_string(loaded->sensors[s].series.values[r]) + ", not " + cell + " (half written?)";
          return out;
        }
      }
    }
    return out;
  }

  // The newest "(N rows)" a feeder has printed as stored, from what it said so far.
  static std::size_t ReportedStored(ChildProcess& feeder) {
    while (feeder.ReadLine(1ms).ok()) {
    }
    static const std::regex stored("stored up to t = [0-9.]+ s \\(([0-9]+) rows?\\)");
    std::size_t newest = 0;
    const std::string& text = feeder.output();
    for (auto it = std::sregex_iterator(text.begin(), text.end(), stored); it != std::sregex_iterator(); ++it)
      newest = std::max<std::size_t>(newest, std::stoul((*it)[1]));
    return newest;
  }

  // Waits until the store holds every row the logger wrote (the logger stopped).
  void WaitForCatchUp(int rows) {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < deadline && ReadStored().rows < static_cast<std::size_t>(rows))
      std::this_thread::sleep_for(100ms);
  }

  // Closes the experiment and compares it with the import of the same files.
  void ExpectClosedEqualsImport() {
    auto closed = RunToEnd({TS_CLI_BIN, "--server", Address(), "--token", kToken, "live-close", kName},
                           dir_.path() / "close.err");
    ASSERT_EQ(closed.exit_code, 0) << closed.out << closed.err;
    fs::copy_file(dir_.path() / "readings.csv", bundle_ / "readings.csv", fs::copy_options::overwrite_existing);
    auto imported = import::ReadBundle(bundle_);
    ASSERT_TRUE(imported.ok()) << imported.status().ToString();
    auto store = store::ExperimentStore::Open(db_);
    ASSERT_TRUE(store.ok());
    auto live = (*store)->Live(kName);
    ASSERT_TRUE(live.ok());
    EXPECT_FALSE(live->live);
    auto loaded = (*store)->Load(kName);
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    ExpectSameExperiment(*imported, *loaded);
  }

  TempDir dir_{"live-kill"};
  fs::path bundle_, db_;
  std::string header_;
  std::vector<std::array<double, 3>> positions_;
  std::uint16_t port_ = 0;
  int starts_ = 0, feeders_ = 0;
  std::unique_ptr<ChildProcess> server_;
};

// A fixed schedule of moments, 150 to 430 ms apart.
std::chrono::milliseconds Pause(int i) { return std::chrono::milliseconds(150 + (i * 97) % 280); }

TEST_F(LiveKillTest, AServerKilledDuringIngestionLosesNoAcknowledgedRowAndHalfWritesNone) {
  Logger logger(dir_.path() / "readings.csv", positions_, header_);
  logger.Start(20ms);
  auto feeder = StartFeeder();
  ASSERT_NE(feeder, nullptr);
  std::size_t previous = 0;
  int kills_with_rows = 0;
  for (int k = 0; k < kKills; ++k) {
    std::this_thread::sleep_for(Pause(k));
    const std::size_t reported = ReportedStored(*feeder);
    ASSERT_EQ(::kill(server_->pid(), SIGKILL), 0);
    (void)server_->Wait(5s);
    const Stored stored = ReadStored();
    EXPECT_EQ(stored.problem, "") << "after kill " << k;
    EXPECT_GE(stored.rows, previous) << "after kill " << k << ": stored rows fell";
    EXPECT_GE(stored.rows, reported) << "after kill " << k << ": the feeder had seen " << reported << " stored";
    if (stored.rows > previous) ++kills_with_rows;
    std::printf("server kill %2d: %zu rows stored (the feeder had reported %zu)\n", k, stored.rows, reported);
    previous = stored.rows;
    StartServerChild();
  }
  logger.Stop();
  WaitForCatchUp(logger.rows());
  const Stored final = ReadStored();
  EXPECT_EQ(final.problem, "");
  EXPECT_EQ(final.rows, static_cast<std::size_t>(logger.rows()));
  EXPECT_GE(kills_with_rows, kKills / 2) << "the kills should land while rows arrive";
  EXPECT_EQ(::kill(feeder->pid(), SIGTERM), 0);
  (void)feeder->Wait(5s);
  ExpectClosedEqualsImport();
}

TEST_F(LiveKillTest, AFeederKilledAndStartedAgainResumesWithoutGapsOrDuplicates) {
  Logger logger(dir_.path() / "readings.csv", positions_, header_);
  logger.Start(20ms);
  std::size_t previous = 0;
  for (int k = 0; k < kKills; ++k) {
    auto feeder = StartFeeder();
    ASSERT_NE(feeder, nullptr);
    std::this_thread::sleep_for(Pause(k));
    ASSERT_EQ(::kill(feeder->pid(), SIGKILL), 0);
    (void)feeder->Wait(5s);
    const Stored stored = ReadStored();
    EXPECT_EQ(stored.problem, "") << "after kill " << k;
    EXPECT_GE(stored.rows, previous) << "after kill " << k;
    std::printf("feeder kill %2d: %zu rows stored of %d written\n", k, stored.rows, logger.rows());
    previous = stored.rows;
  }
  logger.Stop();
  auto last = StartFeeder();
  WaitForCatchUp(logger.rows());
  const Stored final = ReadStored();
  EXPECT_EQ(final.problem, "");
  EXPECT_EQ(final.rows, static_cast<std::size_t>(logger.rows()));
  EXPECT_EQ(::kill(last->pid(), SIGTERM), 0);
  (void)last->Wait(5s);
  ExpectClosedEqualsImport();
}

TEST_F(LiveKillTest, AFeederWithoutATokenIsRefusedAndNothingChanges) {
  Logger logger(dir_.path() / "readings.csv", positions_, header_);
  logger.Start(20ms);
  std::this_thread::sleep_for(200ms);
  logger.Stop();
  auto feeder = StartFeeder("");
  ASSERT_NE(feeder, nullptr);
  auto code = feeder->Wait(20s);
  ASSERT_TRUE(code.ok());
  EXPECT_NE(*code, 0);
  EXPECT_NE(ReadAll(dir_.path() / "feeder-0.err").find("role write"), std::string::npos)
      << ReadAll(dir_.path() / "feeder-0.err");
  EXPECT_EQ(ReadStored().rows, 0u);
}

}  // namespace
}  // namespace ts::testing
