// Restore (ts/store/backup.h) on real files: the backup put in place whole, the file it replaced
// kept with its WAL folded in, and every refusal leaving the database as it was.
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "store_test_support.h"
#include "ts/store/backup.h"

namespace ts::store {
namespace {

namespace fs = std::filesystem;
using testing::Contains;
using testing::Dump;
using testing::ExecRaw;
using testing::MakeExperiment;
using testing::MakeForeignDatabase;
using testing::QueryText;

class RestoreTest : public testing::StoreTest {
 protected:
  // db_file() holding "first"; backup() a copy of it; then "later" added to db_file().
  void SetUp() override {
    {
      auto store = OpenStore();
      ASSERT_NE(store, nullptr);
      ASSERT_TRUE(store->Import(MakeExperiment("first")).ok());
      ASSERT_TRUE(Backup(db_file(), backup()).ok());
      ASSERT_TRUE(store->Import(MakeExperiment("later", 3, 8)).ok());
    }
    before_ = Dump(db_file());
  }
  fs::path backup() const { return dir_.path() / "backup.db"; }
  fs::path kept() const { return dir_.path() / "store.db.before-restore"; }
  std::string Names(const fs::path& file) const {
    return QueryText(file, "SELECT group_concat(name) FROM (SELECT name FROM experiments ORDER BY name)");
  }
  // The refusal `r` left the database and its side files as they were.
  void ExpectRefusedUnchanged(const Result<RestoreReport>& r, StatusCode code, const std::string& says) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), code) << r.status().ToString();
    EXPECT_TRUE(Contains(r.status().message(), says)) << r.status().message();
    EXPECT_EQ(Dump(db_file()), before_);
    EXPECT_FALSE(fs::exists(kept()));
    EXPECT_FALSE(fs::exists(dir_.path() / "store.db.partial"));
  }

  std::string before_;
};

TEST_F(RestoreTest, PutsTheBackupInPlaceAndKeepsTheFileItReplaced) {
  auto restored = Restore(backup(), db_file());
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  EXPECT_EQ(restored->backup.experiments, 1);
  ASSERT_TRUE(restored->kept.has_value());
  EXPECT_EQ(*restored->kept, kept());
  EXPECT_EQ(Dump(db_file()), Dump(backup()));
  EXPECT_EQ(Dump(kept()), before_);
  for (const char* side : {"store.db-wal", "store.db-shm", "store.db.partial", "store.db.partial-journal"})
    EXPECT_FALSE(fs::exists(dir_.path() / side)) << side;
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  auto loaded = store->Load("first");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(MakeExperiment("first"), *loaded);
  EXPECT_EQ(store->Load("later").status().code(), StatusCode::kNotFound);
}

TEST_F(RestoreTest, FoldsTheReplacedFilesWalIntoTheKeptCopy) {
  // A process killed with a commit still in the WAL (no checkpoint, no close): that commit is part
  // of the database replaced, and must be in the copy kept of it.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto store = ExperimentStore::Open(db_file());
    const bool ok = store.ok() && (*store)->Import(MakeExperiment("in-wal", 2, 5)).ok();
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(fs::exists(dir_.path() / "store.db-wal"));
  auto restored = Restore(backup(), db_file());
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  EXPECT_FALSE(fs::exists(dir_.path() / "store.db-wal"));
  EXPECT_EQ(Names(kept()), "first,in-wal,later");
  EXPECT_EQ(Names(db_file()), "first");
}

TEST_F(RestoreTest, RefusedWhileAServerServesTheFile) {
  OpenOptions exclusive;
  exclusive.exclusive = true;
  auto server = ExperimentStore::Open(db_file(), exclusive);
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  before_ = Dump(db_file());
  ExpectRefusedUnchanged(Restore(backup(), db_file()), StatusCode::kUnavailable,
                         "cannot restore into '" + db_file().string() + "' while a tunnelsight-server serves it");
}

TEST_F(RestoreTest, RefusedWhileAnotherProcessHasTheFileOpen) {
  auto reader = OpenStore();  // the CLI's local mode takes no lock, but holds the file open
  ASSERT_NE(reader, nullptr);
  ExpectRefusedUnchanged(Restore(backup(), db_file()), StatusCode::kUnavailable,
                         "'" + db_file().string() + "' is open in another process");
}

TEST_F(RestoreTest, RefusesABackupOfANewerSchemaNamingBothVersions) {
  ExecRaw(backup(), "INSERT INTO schema_version (version, applied_at) VALUES (99, 0)");
  ExpectRefusedUnchanged(Restore(backup(), db_file()), StatusCode::kInvalidArgument,
                         "the backup '" + backup().string() + "' has schema version 99, newer than this build");
}

TEST_F(RestoreTest, RefusesADamagedOrForeignBackup) {
  std::string bytes = testing::ReadAll(backup());
  ASSERT_GT(bytes.size(), 8192u);
  for (std::size_t i = 4096; i < 8192; ++i) bytes[i] = '\x5a';  // page 2 and on, overwritten
  testing::WriteAll(dir_.path() / "damaged.db", bytes);
  auto damaged = Restore(dir_.path() / "damaged.db", db_file());
  ExpectRefusedUnchanged(damaged, StatusCode::kInvalidArgument, "damaged.db");
  const fs::path foreign = dir_.path() / "foreign.db";
  MakeForeignDatabase(foreign);
  ExpectRefusedUnchanged(Restore(foreign, db_file()), StatusCode::kInvalidArgument,
                         "'" + foreign.string() + "' is not a tunnelsight database");
  ExpectRefusedUnchanged(Restore(dir_.path() / "missing.db", db_file()), StatusCode::kNotFound, "missing.db");
}

TEST_F(RestoreTest, RefusedWhileAnEarlierRestoresCopyIsKept) {
  testing::WriteAll(kept(), "an earlier database");
  auto r = Restore(backup(), db_file());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kAlreadyExists);
  EXPECT_TRUE(Contains(r.status().message(), "'" + kept().string() + "' exists")) << r.status().message();
  EXPECT_EQ(Dump(db_file()), before_);
  EXPECT_EQ(testing::ReadAll(kept()), "an earlier database");
}

TEST_F(RestoreTest, IntoAMissingFileMakesIt) {
  const fs::path fresh = dir_.path() / "fresh.db";
  auto restored = Restore(backup(), fresh);
  ASSERT_TRUE(restored.ok()) << restored.status().ToString();
  EXPECT_FALSE(restored->kept.has_value());
  EXPECT_EQ(Names(fresh), "first");
}

}  // namespace
}  // namespace ts::store
