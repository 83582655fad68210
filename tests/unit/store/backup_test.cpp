// Backup (ts/store/backup.h) on real files: a copy of what was committed, checked and renamed into
// place, taken beside a writer that holds its write transaction open; refusals naming the file.
#include "ts/store/backup.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

#include "store_test_support.h"

namespace ts::store {
namespace {

namespace fs = std::filesystem;
using testing::Contains;
using testing::Dump;
using testing::MakeExperiment;
using testing::MakeForeignDatabase;
using testing::QueryText;

class BackupTest : public testing::StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
    ASSERT_TRUE(store_->Import(MakeExperiment("first")).ok());
    ASSERT_TRUE(store_->Import(MakeExperiment("second", 4, 30)).ok());
  }
  fs::path out() const { return dir_.path() / "copy.db"; }

  std::unique_ptr<ExperimentStore> store_;
};

TEST_F(BackupTest, CopiesEveryExperimentWhileTheStoreIsOpenAndChecksTheCopy) {
  auto report = Backup(db_file(), out());
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  EXPECT_EQ(report->file, out());
  EXPECT_EQ(report->experiments, 2);
  EXPECT_EQ(report->schema_version, store_->schema_version());
  EXPECT_EQ(report->integrity, "ok");
  EXPECT_EQ(report->bytes, fs::file_size(out()));
  EXPECT_GT(report->pages, 0);
  EXPECT_FALSE(fs::exists(dir_.path() / "copy.db.partial"));
  EXPECT_FALSE(fs::exists(dir_.path() / "copy.db-wal"));
  EXPECT_EQ(QueryText(out(), "PRAGMA journal_mode"), "delete");  // one file, nothing beside it
  EXPECT_EQ(Dump(out()), Dump(db_file()));
  auto copy = ExperimentStore::Open(out());
  ASSERT_TRUE(copy.ok()) << copy.status().ToString();
  for (const char* name : {"first", "second"}) {
    auto a = store_->Load(name);
    auto b = (*copy)->Load(name);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    testing::ExpectSameExperiment(*a, *b);
  }
}

TEST_F(BackupTest, HoldsWhatWasCommittedWhenItBeganNotAWriteStillOpen) {
  // Another connection inside its write transaction: the backup neither waits for it nor copies it.
  sqlite3* writer = nullptr;
  ASSERT_EQ(sqlite3_open(db_file().c_str(), &writer), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(writer, "PRAGMA foreign_keys = ON; BEGIN IMMEDIATE; DELETE FROM experiments WHERE name = 'first'",
                   nullptr, nullptr, nullptr),
      SQLITE_OK);
  auto report = Backup(db_file(), out());
  sqlite3_exec(writer, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(writer);
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  EXPECT_EQ(report->experiments, 2);
  EXPECT_EQ(QueryText(out(), "SELECT group_concat(name) FROM (SELECT name FROM experiments ORDER BY name)"),
            "first,second");
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM experiments"), "1");
}

TEST_F(BackupTest, RefusesAnExistingFileUnlessAskedToReplaceIt) {
  testing::WriteAll(out(), "keep me");
  auto refused = Backup(db_file(), out());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kAlreadyExists);
  EXPECT_TRUE(Contains(refused.status().message(), "'" + out().string() + "' exists")) << refused.status().message();
  EXPECT_EQ(testing::ReadAll(out()), "keep me");
  BackupOptions replace;
  replace.replace_existing = true;
  auto replaced = Backup(db_file(), out(), replace);
  ASSERT_TRUE(replaced.ok()) << replaced.status().ToString();
  EXPECT_EQ(QueryText(out(), "SELECT COUNT(*) FROM experiments"), "2");
}

TEST_F(BackupTest, RefusesToOverwriteTheDatabaseItself) {
  BackupOptions replace;
  replace.replace_existing = true;
  auto refused = Backup(db_file(), db_file(), replace);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(Contains(refused.status().message(), "would be the database itself")) << refused.status().message();
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM experiments"), "2");
}

TEST_F(BackupTest, NamesAMissingDatabaseAndOneThatIsNotTunnelsights) {
  auto missing = Backup(dir_.path() / "none.db", out());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(missing.status().message(), "none.db")) << missing.status().message();
  EXPECT_FALSE(fs::exists(dir_.path() / "none.db"));  // not created
  const fs::path other = dir_.path() / "other.db";
  MakeForeignDatabase(other);
  auto foreign = Backup(other, out());
  ASSERT_FALSE(foreign.ok());
  EXPECT_TRUE(Contains(foreign.status().message(), "'" + other.string() + "' is not a tunnelsight database"))
      << foreign.status().message();
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(BackupTest, AFailedCopyLeavesNoFileBehind) {
  const fs::path nowhere = dir_.path() / "no-such-folder" / "copy.db";
  auto failed = Backup(db_file(), nowhere);
  ASSERT_FALSE(failed.ok());
  EXPECT_TRUE(Contains(failed.status().message(), nowhere.string() + ".partial")) << failed.status().message();
  EXPECT_FALSE(fs::exists(nowhere.parent_path()));
}

TEST_F(BackupTest, WaitsForNoOtherWriterOfTheSameCopyAndReusesAStaleOne) {
  const fs::path partial = dir_.path() / "copy.db.partial";
  const int fd = ::open(partial.c_str(), O_RDWR | O_CREAT, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "half", 4), 4);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // as another backup of the same copy would
  auto busy = Backup(db_file(), out());
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.status().code(), StatusCode::kUnavailable);
  EXPECT_TRUE(Contains(busy.status().message(), partial.string())) << busy.status().message();
  EXPECT_FALSE(fs::exists(out()));
  ::close(fd);  // its writer died: the partial file stays, unlocked
  auto done = Backup(db_file(), out());
  ASSERT_TRUE(done.ok()) << done.status().ToString();
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_EQ(QueryText(out(), "SELECT COUNT(*) FROM experiments"), "2");
}

}  // namespace
}  // namespace ts::store
