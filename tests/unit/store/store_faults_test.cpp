// Store faults done for real (issue 15, finding 6): bytes overwritten inside the database file, a
// 0-byte and a foreign database, a second exclusive opener in another process, and a delete on a
// file system that is full (a tmpfs of 8 MiB, mounted in a private mount namespace of a child).
#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "store_test_support.h"

namespace ts::store {
namespace {

namespace fs = std::filesystem;
using testing::ExecRaw;
using testing::MakeExperiment;
using testing::QueryText;

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The little-endian bytes of `values` as the store writes them.
std::string Bytes(const std::vector<float>& values) {
  std::string out(values.size() * 4, '\0');
  std::memcpy(out.data(), values.data(), out.size());  // the tests run on little-endian hosts
  return out;
}

class StoreFaultsTest : public testing::StoreTest {};

// An experiment whose sensor S2 holds values found nowhere else in the file.
core::Experiment WithMarkedSensor(const std::string& name) {
  core::Experiment e = MakeExperiment(name, 6, 64);
  for (std::size_t i = 0; i < e.sensors[2].series.values.size(); ++i)
    e.sensors[2].series.values[i] = 4321.0f + 0.125f * static_cast<float>(i);
  return e;
}

// Overwrites, inside the database file, 4 bytes in the middle of sensor S2's stored values with
// the float 2.7e38. The store must be closed (its WAL checkpointed into the file).
void DamageMarkedSensor(const fs::path& file, const core::Experiment& e) {
  std::string bytes = testing::ReadAll(file);
  const std::string stored = Bytes(e.sensors[2].series.values);
  const std::size_t at = bytes.find(stored.substr(64, 32));
  ASSERT_NE(at, std::string::npos) << "the values were not found in the file";
  const float huge = 2.7e38f;
  std::memcpy(bytes.data() + at + 8, &huge, 4);
  testing::WriteAll(file, bytes);
}

TEST_F(StoreFaultsTest, ValuesOverwrittenInTheFileAreAnErrorNamingExperimentAndSensorNeverANumber) {
  const core::Experiment e = WithMarkedSensor("damaged");
  {
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    ASSERT_TRUE(store->Import(e).ok());
    ASSERT_TRUE(store->Import(MakeExperiment("intact")).ok());
  }
  DamageMarkedSensor(db_file(), e);
  const std::string damaged_file = testing::ReadAll(db_file());
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  auto loaded = store->Load("damaged");
  ASSERT_FALSE(loaded.ok()) << "a damaged series was served as numbers";
  EXPECT_EQ(loaded.status().code(), StatusCode::kIoError);
  EXPECT_TRUE(Contains(loaded.status().message(), "experiment 'damaged' sensor 'S2'")) << loaded.status().message();
  EXPECT_TRUE(Contains(loaded.status().message(), "CRC-32")) << loaded.status().message();
  // The rest is still served, and reading changed nothing in the file.
  auto intact = store->Load("intact");
  ASSERT_TRUE(intact.ok()) << intact.status().ToString();
  testing::ExpectSameExperiment(MakeExperiment("intact"), *intact);
  EXPECT_TRUE(store->List().ok());
  store.reset();
  EXPECT_EQ(testing::ReadAll(db_file()), damaged_file);
}

TEST_F(StoreFaultsTest, DamagedSharedTimesAreAnErrorNamingASensor) {
  core::Experiment e = MakeExperiment("times", 4, 64);
  for (auto& s : e.sensors) {
    for (std::size_t i = 0; i < s.series.times_s.size(); ++i) s.series.times_s[i] = 777.0 + 0.5 * static_cast<double>(i);
  }
  {
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    ASSERT_TRUE(store->Import(e).ok());
  }
  std::string bytes = testing::ReadAll(db_file());
  std::string stored(e.sensors[0].series.times_s.size() * 8, '\0');
  std::memcpy(stored.data(), e.sensors[0].series.times_s.data(), stored.size());
  const std::size_t at = bytes.find(stored.substr(80, 64));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 17] = static_cast<char>(bytes[at + 17] ^ 0x40);
  testing::WriteAll(db_file(), bytes);
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  auto loaded = store->Load("times");
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(Contains(loaded.status().message(), "experiment 'times' sensor 'S")) << loaded.status().message();
  EXPECT_TRUE(Contains(loaded.status().message(), "stored times are damaged")) << loaded.status().message();
}

TEST_F(StoreFaultsTest, MigrationGivesRowsStoredBeforeChecksumsTheirChecksums) {
  const core::Experiment e = WithMarkedSensor("old");
  {
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    ASSERT_TRUE(store->Import(e).ok());
  }
  // Back to the schema of version 1, rows and all: no checksum columns, no ignition time, no live rows.
  ExecRaw(db_file(),
          "ALTER TABLE timebases DROP COLUMN times_crc32; ALTER TABLE sensors DROP COLUMN values_crc32; "
          "ALTER TABLE signals DROP COLUMN values_crc32; ALTER TABLE experiments DROP COLUMN fire_ignition_s; "
          "ALTER TABLE experiments DROP COLUMN live; ALTER TABLE experiments DROP COLUMN live_late_window_s; "
          "DROP TABLE live_rows; DELETE FROM schema_version WHERE version >= 2");
  {
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    EXPECT_EQ(store->schema_version(), 4);  // 002, 003 and 004 applied again
    EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM experiments WHERE live = 0"), "1");
    EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM experiments WHERE fire_ignition_s IS NULL"), "1");
    EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM sensors WHERE values_crc32 IS NULL"), "0");
    EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM timebases WHERE times_crc32 IS NULL"), "0");
    EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM signals WHERE values_crc32 IS NULL"), "0");
    auto loaded = store->Load("old");
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    testing::ExpectSameExperiment(e, *loaded);
  }
  // Damage from here on is caught in the migrated rows too.
  DamageMarkedSensor(db_file(), e);
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  auto loaded = store->Load("old");
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(Contains(loaded.status().message(), "sensor 'S2'")) << loaded.status().message();
}

TEST_F(StoreFaultsTest, AZeroByteFileIsRefusedUnlessAskedToCreateAndIsLeftAlone) {
  testing::WriteAll(db_file(), "");
  auto refused = ExperimentStore::Open(db_file());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(refused.status().message(), "'" + db_file().string() + "'")) << refused.status().message();
  EXPECT_TRUE(Contains(refused.status().message(), "empty")) << refused.status().message();
  EXPECT_TRUE(Contains(refused.status().message(), "--create-db")) << refused.status().message();
  EXPECT_EQ(fs::file_size(db_file()), 0u);

  OpenOptions create;
  create.create_in_empty_file = true;
  auto made = ExperimentStore::Open(db_file(), create);
  ASSERT_TRUE(made.ok()) << made.status().ToString();
  ASSERT_TRUE((*made)->Import(MakeExperiment("new")).ok());
  made->reset();
  // Once it is a tunnelsight database it opens without being asked.
  auto again = OpenStore();
  ASSERT_NE(again, nullptr);
  EXPECT_TRUE(again->Load("new").ok());
}

TEST_F(StoreFaultsTest, AnotherProgramsDatabaseIsRefusedEvenWhenAskedToCreateAndIsLeftAlone) {
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db_file().c_str(), &raw), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(raw, "CREATE TABLE notes (id INTEGER PRIMARY KEY, text TEXT); INSERT INTO notes VALUES (1, 'keep')",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  const std::string before = testing::Dump(db_file());
  const std::string mode = QueryText(db_file(), "PRAGMA journal_mode");
  for (bool create : {false, true}) {
    OpenOptions options;
    options.create_in_empty_file = create;
    auto store = ExperimentStore::Open(db_file(), options);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.status().code(), StatusCode::kInvalidArgument);
    EXPECT_TRUE(Contains(store.status().message(), "'" + db_file().string() + "'")) << store.status().message();
    EXPECT_TRUE(Contains(store.status().message(), "not a tunnelsight one")) << store.status().message();
    EXPECT_TRUE(Contains(store.status().message(), "notes")) << store.status().message();
  }
  EXPECT_EQ(testing::Dump(db_file()), before);
  EXPECT_EQ(QueryText(db_file(), "PRAGMA journal_mode"), mode);  // not even turned to WAL
}

TEST_F(StoreFaultsTest, AMissingFileIsCreatedWholeAndNothingIsLeftBeside) {
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  for (const auto& entry : fs::directory_iterator(dir_.path()))
    EXPECT_FALSE(Contains(entry.path().filename().string(), ".new-")) << entry.path();
  EXPECT_EQ(QueryText(db_file(), "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(QueryText(db_file(), "SELECT MAX(version) FROM schema_version"), std::to_string(store->schema_version()));
}

// Runs `body` in a child process; its exit code (128 + signal when a signal ended it).
template <typename Body>
int InChild(Body body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(body());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST_F(StoreFaultsTest, ASecondExclusiveOpenerInAnotherProcessIsRefusedWhileReadersStillOpen) {
  OpenOptions exclusive;
  exclusive.exclusive = true;
  auto first = ExperimentStore::Open(db_file(), exclusive);
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  ASSERT_TRUE((*first)->Import(MakeExperiment("served")).ok());
  // Another process (a second server) is refused, naming the file and this process.
  const int code = InChild([&] {
    auto second = ExperimentStore::Open(db_file(), exclusive);
    if (second.ok()) return 1;
    if (second.status().code() != StatusCode::kUnavailable) return 2;
    if (!Contains(second.status().message(), "'" + db_file().string() + "'")) return 3;
    if (!Contains(second.status().message(), "already served")) return 4;
    if (!Contains(second.status().message(), std::to_string(::getppid()))) return 5;
    // A plain opener (the CLI's local mode) still reads beside it.
    auto reader = ExperimentStore::Open(db_file());
    if (!reader.ok() || !(*reader)->Load("served").ok()) return 6;
    return 0;
  });
  EXPECT_EQ(code, 0);
  // In this process too.
  auto same_process = ExperimentStore::Open(db_file(), exclusive);
  EXPECT_EQ(same_process.status().code(), StatusCode::kUnavailable);
  // Once the first is gone, the next one may serve it.
  first->reset();
  auto next = ExperimentStore::Open(db_file(), exclusive);
  EXPECT_TRUE(next.ok()) << next.status().ToString();
}

// The full-disk scenario, in a child with a private mount namespace and a tmpfs of 8 MiB. Exit
// codes: 0 passed, 77 no tmpfs could be mounted, others the step that failed (said on stderr).
int FullDiskScenario(const fs::path& mount_point) {
  auto files = [&mount_point] {
    std::string out;
    for (const auto& entry : fs::directory_iterator(mount_point))
      out += " " + entry.path().filename().string() + "=" + std::to_string(entry.file_size());
    return out;
  };
  auto fail = [&files](int code, const std::string& why) {
    std::fprintf(stderr, "full-disk scenario, step %d: %s; files:%s\n", code, why.c_str(), files().c_str());
    return code;
  };
  const uid_t uid = ::geteuid();
  const gid_t gid = ::getegid();
  if (uid == 0) {
    if (::unshare(CLONE_NEWNS) != 0) return 77;
  } else {
    // Unprivileged: a user namespace of our own, in which mounting a tmpfs is allowed.
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) return 77;
    auto write = [](const char* file, const std::string& text) {
      const int fd = ::open(file, O_WRONLY);
      const bool ok = fd >= 0 && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
      if (fd >= 0) ::close(fd);
      return ok;
    };
    write("/proc/self/setgroups", "deny");
    if (!write("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1\n") ||
        !write("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1\n"))
      return 77;
  }
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return 77;
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=8m") != 0) return 77;

  const fs::path db = mount_point / "full.db";
  OpenOptions with_reserve;
  with_reserve.reserve_bytes = 1u << 20;
  {
    auto store = ExperimentStore::Open(db, with_reserve);
    if (!store.ok()) return fail(1, store.status().ToString());
    for (int i = 0; i < 4; ++i) {  // about 0.5 MiB each
      Status st = (*store)->Import(MakeExperiment("e" + std::to_string(i), 64, 2000));
      if (!st.ok()) return fail(2, st.ToString());
    }
  }  // closed: the WAL is checkpointed and removed, so no slack is left in it
  auto store = ExperimentStore::Open(db, with_reserve);
  if (!store.ok()) return fail(3, store.status().ToString());
  OpenOptions no_reserve;
  no_reserve.reserve_bytes = 0;
  auto bare = ExperimentStore::Open(db, no_reserve);
  if (!bare.ok()) return fail(4, bare.status().ToString());
  std::fprintf(stderr, "before filling:%s\n", files().c_str());
  // Fill the file system to the last byte.
  {
    const int fd = ::open((mount_point / "filler").c_str(), O_WRONLY | O_CREAT, 0600);
    const std::string block(4096, 'x');
    while (::write(fd, block.data(), block.size()) > 0) {
    }
    while (::write(fd, block.data(), 1) > 0) {
    }
    ::close(fd);
  }
  // Without a reserve the delete fails, as it did before: the fault is real.
  const Status without = (*bare)->Delete("e0");
  if (without.ok() || !Contains(without.message(), "full")) return fail(5, "delete without a reserve: " + without.ToString());
  Status full_import = (*store)->Import(MakeExperiment("more", 16, 2000));
  if (full_import.ok()) return fail(6, "an import succeeded on the full disk");
  // With it, the delete goes through, and the rest is intact.
  const Status with = (*store)->Delete("e0");
  if (!with.ok()) return fail(7, "delete with the reserve: " + with.ToString());
  if ((*store)->Load("e0").status().code() != StatusCode::kNotFound) return fail(8, "e0 still there");
  auto e1 = (*store)->Load("e1");
  if (!e1.ok() || e1->sensors.size() != 64) return fail(9, "e1 after the delete: " + e1.status().ToString());
  auto list = (*bare)->List();
  if (!list.ok() || list->size() != 3) return fail(10, "the other connection's list: " + list.status().ToString());
  // A second delete on the still full disk: the WAL space the first one used is reused.
  const Status second = (*store)->Delete("e1");
  if (!second.ok()) return fail(11, "a second delete: " + second.ToString());
  store->reset();
  bare->reset();
  auto reopened = ExperimentStore::Open(db, with_reserve);
  if (!reopened.ok()) return fail(12, reopened.status().ToString());
  auto after = (*reopened)->List();
  if (!after.ok() || after->size() != 2 || after->front().name != "e2")
    return fail(13, "after reopening: " + after.status().ToString());
  return 0;
}

TEST_F(StoreFaultsTest, DeleteWorksOnAFullFileSystem) {
  const fs::path mount_point = dir_.path() / "small-fs";
  fs::create_directory(mount_point);
  const int code = InChild([&] { return FullDiskScenario(mount_point); });
  if (code == 77) GTEST_SKIP() << "no tmpfs could be mounted in a private mount namespace here";
  EXPECT_EQ(code, 0) << "see the step on stderr";
}

}  // namespace
}  // namespace ts::store
