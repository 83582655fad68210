// Crash safety of an import: the real `tunnelsight import` CLI, on a database file that already
// holds the sample experiment, killed with SIGKILL at seeded random moments, again and again on the
// same file. After each kill the file passes PRAGMA integrity_check, the new experiment is either
// whole (every table's rows, every sensor and sample, equal to a clean import's) or absent (every
// table's rows as before), the sample experiment is unchanged, and a real tunnelsight-server
// started on the file serves exactly what it served before (list, info, a probe).
//
// The moments, in turn: uniform over a clean import's whole run; within its write transaction's
// length after the CLI takes SQLite's WAL write lock; within its remaining run after it releases the
// lock (the lock watched in /proc/locks, the lengths from calibration runs). So kills land before,
// inside and after the transaction whatever the machine's load; each says whether the lock was held.
// TS_CRASH_SEED picks another seed; every trial prints its moment and what it found.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include "dense_experiment.h"
#include "served_snapshot.h"
#include "store_census.h"
#include "test_support.h"
#include "ts/client/client.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/same_experiment.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::duration<double, std::milli>;

constexpr int kTrials = 50;           // at least
constexpr int kMaxTrials = 150;       // at most, when a phase is still short of kEnoughPerPhase
constexpr int kEnoughPerPhase = 10;  // kills inside the write transaction, imports left whole, left absent
constexpr const char* kDense = "memorial-615b-dense";
constexpr double kDenseStepS = 0.5;  // 5,015 sample times x 226 series: a clean import of about a second

std::int64_t WalBytes(const fs::path& db) {
  struct stat st {};
  return ::stat((db.string() + "-wal").c_str(), &st) == 0 ? static_cast<std::int64_t>(st.st_size) : 0;
}

// Whether `pid` holds SQLite's WAL write lock: the exclusive POSIX lock on byte 120 of the -shm
// file (WALINDEX_LOCK_OFFSET + WAL_WRITE_LOCK), taken for a write transaction's whole life.
bool InWriteTransaction(pid_t pid) {
  std::ifstream locks("/proc/locks");
  const std::string owner = " " + std::to_string(pid) + " ";
  for (std::string line; std::getline(locks, line);) {
    if (line.find("POSIX") != std::string::npos && line.find(" WRITE ") != std::string::npos &&
        line.find(owner) != std::string::npos && line.size() > 8 && line.ends_with(" 120 120")) {
      return true;
    }
  }
  return false;
}

// Bytes `pid` has read through read(2) and its kind (rchar in /proc/PID/io); 0 when unreadable.
std::uint64_t BytesRead(pid_t pid) {
  std::ifstream io("/proc/" + std::to_string(pid) + "/io");
  for (std::string line; std::getline(io, line);) {
    if (line.rfind("rchar:", 0) == 0) return std::stoull(line.substr(6));
  }
  return 0;
}

// Whether `pid` holds the write lock of the import itself: the store takes it briefly when it
// opens, before the CLI reads the bundle, so only a lock held once all `bundle_bytes` were read counts.
bool InImportTransaction(pid_t pid, std::uint64_t bundle_bytes) {
  return BytesRead(pid) >= bundle_bytes && InWriteTransaction(pid);
}

std::uint64_t FolderBytes(const fs::path& dir) {
  std::uint64_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.file_size();
  return n;
}

// Whether `pid` (our child) has exited; it is left for ChildProcess::Wait to reap.
bool Exited(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0;
}

std::vector<std::string> ImportArgv(const fs::path& db, const fs::path& bundle) {
  return {TS_CLI_BIN, "--db", db.string(), "import", bundle.string()};
}

// A clean import, watching the CLI: when it took and released the import's write lock and when it
// exited, in ms from the spawn.
struct Calibration {
  double lock_from_ms = 0, lock_to_ms = 0, end_ms = 0;
};

Result<Calibration> CalibratedImport(const fs::path& db, const fs::path& bundle) {
  const std::uint64_t bundle_bytes = FolderBytes(bundle);
  const auto start = Clock::now();
  auto child = ChildProcess::Start(ImportArgv(db, bundle));
  if (!child.ok()) return child.status();
  const pid_t pid = (*child)->pid();
  Calibration c;
  while (true) {
    const double now = Ms(Clock::now() - start).count();
    if (InImportTransaction(pid, bundle_bytes)) {
      if (c.lock_from_ms == 0) c.lock_from_ms = now;
      c.lock_to_ms = now;
    }
    if (Exited(pid)) break;
    std::this_thread::sleep_for(1ms);
  }
  c.end_ms = Ms(Clock::now() - start).count();
  auto code = (*child)->Wait(10s);
  if (!code.ok()) return code.status();
  if (*code != 0 || c.lock_from_ms == 0) {
    return Status::Internal("clean import exited " + std::to_string(*code) +
                            " (write lock seen: " + (c.lock_from_ms > 0 ? "yes" : "no") + "): " + (*child)->output());
  }
  return c;
}

Result<core::Experiment> LoadFrom(const fs::path& db, const std::string& name) {
  auto store = store::ExperimentStore::Open(db);
  if (!store.ok()) return store.status();
  return (*store)->Load(name);
}

// What a tunnelsight-server started on `db` serves.
Result<std::string> ServedBy(const fs::path& db, const fs::path& stderr_file) {
  auto server = StartServer(TS_SERVER_BIN, {"--db", db.string(), "--threads", "2"}, stderr_file);
  if (!server.ok()) return server.status();
  auto c = client::Client::Connect("127.0.0.1", server->port);
  if (!c.ok()) return c.status();
  auto snapshot = ServedSnapshot(**c);
  c->reset();
  auto code = server->process->Terminate(10s);
  if (!code.ok()) return code.status();
  return snapshot;
}

unsigned Seed() {
  const char* env = std::getenv("TS_CRASH_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 615u;
}

TEST(CrashImportTest, AnImportKilledAtRandomMomentsLeavesTheExperimentWholeOrAbsentAndTheRestServed) {
  TempDir dir("crash");
  const fs::path base = dir.path() / "base.db", clean = dir.path() / "clean.db", db = dir.path() / "trial.db";
  const fs::path bundle = dir.path() / "dense";
  ASSERT_TRUE(MakeSampleDatabase(base).ok());
  {
    auto sample = import::ReadBundle(fs::path(TS_SAMPLES_DIR) / "memorial-615b");
    ASSERT_TRUE(sample.ok()) << sample.status().ToString();
    auto dense = bench::Resample(*sample, {kDense, 0, 2507, kDenseStepS});
    ASSERT_TRUE(dense.ok()) << dense.status().ToString();
    ASSERT_TRUE(import::WriteBundle(*dense, bundle).ok());
  }
  // Three clean imports (the first warms the caches); the last one's moments, and its file as the
  // reference. The write lock is held for some 30 ms, watched every millisecond: a watcher kept off
  // the cores that long (ctest runs other tests beside this one) misses it, so a calibration that
  // saw no lock is tried again, up to 10 times in all.
  Calibration cal;
  for (int good = 0, tries = 0; good < 3; ++tries) {
    std::error_code ec;
    fs::remove(clean, ec);
    fs::copy_file(base, clean);
    auto calibration = CalibratedImport(clean, bundle);
    if (!calibration.ok() && calibration.status().message().find("write lock seen: no") != std::string::npos &&
        tries < 10) {
      std::printf("[crash] calibration %d saw no write lock; again\n", tries);
      continue;
    }
    ASSERT_TRUE(calibration.ok()) << calibration.status().ToString();
    cal = *calibration;
    ++good;
  }
  auto sample_ref = LoadFrom(base, "memorial-615b");
  auto dense_ref = LoadFrom(clean, kDense);
  ASSERT_TRUE(sample_ref.ok() && dense_ref.ok());
  auto census_absent = TakeCensus(base), census_whole = TakeCensus(clean);
  ASSERT_TRUE(census_absent.ok() && census_whole.ok());
  ASSERT_EQ(census_absent->integrity, "ok");
  ASSERT_FALSE(RowDifferences(*census_absent, *census_whole).empty());
  auto served_absent = ServedBy(base, dir.path() / "server-base.txt");
  auto served_whole = ServedBy(clean, dir.path() / "server-clean.txt");
  ASSERT_TRUE(served_absent.ok()) << served_absent.status().ToString();
  ASSERT_TRUE(served_whole.ok()) << served_whole.status().ToString();

  const unsigned seed = Seed();
  const double lock_ms = cal.lock_to_ms - cal.lock_from_ms, tail_ms = cal.end_ms - cal.lock_to_ms;
  std::printf(
      "[crash] seed %u; clean import: write lock %.1f .. %.1f ms, exit at %.1f ms; moments, in turn: "
      "uniform in [0, %.1f] ms from the start, in [0, %.1f] ms after the write lock is taken, in [0, %.1f] ms "
      "after it is released\n",
      seed, cal.lock_from_ms, cal.lock_to_ms, cal.end_ms, cal.end_ms, lock_ms, tail_ms + 10);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> anywhere(0, cal.end_ms), in_write(0, lock_ms), after(0, tail_ms + 10);
  const char* const kFrom[] = {"start +", "lock +", "unlock +"};

  const std::uint64_t bundle_bytes = FolderBytes(bundle);
  fs::copy_file(base, db);
  int absent = 0, whole = 0, inside_transaction = 0, finished = 0;
  // At least kTrials, and on until every phase was hit kEnoughPerPhase times (a loaded machine can
  // stretch or shrink the transaction against the calibration), at most kMaxTrials.
  const auto enough = [&] {
    return inside_transaction >= kEnoughPerPhase && whole >= kEnoughPerPhase && absent >= kEnoughPerPhase;
  };
  int trials = 0;
  for (int trial = 0; trial < kMaxTrials && (trial < kTrials || !enough()); ++trial, ++trials) {
    // Trials 1, 4, ... wait for the transaction to begin, 2, 5, ... for it to end (polling
    // /proc/locks), so that the moments fall where they should whatever the machine's load.
    const int from = trial % 3;
    const double moment_ms = from == 0 ? anywhere(rng) : from == 1 ? in_write(rng) : after(rng);
    auto start = Clock::now();
    auto child = ChildProcess::Start(ImportArgv(db, bundle));
    ASSERT_TRUE(child.ok()) << child.status().ToString();
    const pid_t pid = (*child)->pid();
    for (bool seen = false; from > 0 && !Exited(pid) && Clock::now() - start < 30s;) {
      const bool held = InImportTransaction(pid, bundle_bytes);
      seen = seen || held;
      if (from == 1 ? held : seen && !held) break;
      std::this_thread::sleep_for(500us);
    }
    if (from > 0) start = Clock::now();
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(Ms(moment_ms)));
    const bool in_transaction = InWriteTransaction(pid);
    const std::int64_t wal = WalBytes(db);
    ::kill(pid, SIGKILL);
    auto code = (*child)->Wait(10s);
    ASSERT_TRUE(code.ok()) << code.status().ToString();
    if (*code == 0) ++finished;

    auto census = TakeCensus(db);
    ASSERT_TRUE(census.ok()) << census.status().ToString();
    EXPECT_EQ(census->integrity, "ok") << "trial " << trial;
    const bool present = RowDifferences(*census_whole, *census).empty();
    const bool gone = RowDifferences(*census_absent, *census).empty();
    EXPECT_TRUE(present || gone) << "trial " << trial << " (kill at " << moment_ms
                                 << " ms): neither whole nor absent: " << RowDifferences(*census_absent, *census);
    present ? ++whole : ++absent;
    if (in_transaction) ++inside_transaction;
    std::printf("[crash] trial %2d: kill at %-8s %6.1f ms, %s, WAL %8lld bytes, exit %3d -> %s\n", trial, kFrom[from],
                moment_ms, in_transaction ? "in the write transaction" : "outside a transaction  ",
                static_cast<long long>(wal), *code,
                present ? "whole"
                : gone  ? "absent"
                        : "PARTIAL");

    auto sample_now = LoadFrom(db, "memorial-615b");
    ASSERT_TRUE(sample_now.ok()) << sample_now.status().ToString();
    ExpectSameExperiment(*sample_ref, *sample_now);
    auto dense_now = LoadFrom(db, kDense);
    if (present) {
      ASSERT_TRUE(dense_now.ok()) << dense_now.status().ToString();
      ExpectSameExperiment(*dense_ref, *dense_now);
    } else {
      EXPECT_EQ(dense_now.status().code(), StatusCode::kNotFound) << dense_now.status().ToString();
    }
    auto served = ServedBy(db, dir.path() / "server-trial.txt");
    ASSERT_TRUE(served.ok()) << served.status().ToString();
    const std::string& expected = present ? *served_whole : *served_absent;
    EXPECT_EQ(*served, expected) << "trial " << trial << ": not served any more:\n" << MissingLines(expected, *served);
    if (::testing::Test::HasFailure()) return;

    if (present) {  // back to the state before the import, for the next trial
      auto store = store::ExperimentStore::Open(db);
      ASSERT_TRUE(store.ok());
      ASSERT_TRUE((*store)->Delete(kDense).ok());
      store->reset();
      auto deleted = TakeCensus(db);
      ASSERT_TRUE(deleted.ok());
      ASSERT_EQ(RowDifferences(*census_absent, *deleted), "") << "trial " << trial << ": the delete left rows";
    }
  }
  std::printf(
      "[crash] %d trials: %d killed inside the write transaction; %d absent, %d whole (%d finished before "
      "the kill); 0 failures\n",
      trials, inside_transaction, absent, whole, finished);
  // The trials must have hit every phase, else they proved less than they claim.
  EXPECT_GE(inside_transaction, kEnoughPerPhase);
  EXPECT_GE(whole, kEnoughPerPhase);
  EXPECT_GE(absent, kEnoughPerPhase);
}

}  // namespace
}  // namespace ts::testing
