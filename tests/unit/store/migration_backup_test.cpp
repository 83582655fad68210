// Upgrades: every database fixture of tests/data/db (made by an earlier schema's build with its
// make-fixtures script) opened by this build, migrated, backed up first when migrations were
// pending, and holding the values of a fresh import of the same bundles; the backup Open takes
// before migrating an older schema; a newer schema refused.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "store_test_support.h"
#include "ts/import/bundle.h"
#include "ts/store/backup.h"

namespace ts::store {
namespace {

namespace fs = std::filesystem;
using testing::Contains;
using testing::ExecRaw;
using testing::MakeExperiment;
using testing::QueryText;

const fs::path kFixtures = fs::path(TS_TEST_DATA_DIR) / "db";
const fs::path kRepository = fs::path(TS_SAMPLES_DIR).parent_path();

struct FixtureExperiment {
  std::string name;
  fs::path bundle;
  bool open = false;  // still live
};

// schema-N.bundles: "NAME BUNDLE [open]" per line, BUNDLE relative to the repository.
std::vector<FixtureExperiment> ReadBundleList(const fs::path& list) {
  std::vector<FixtureExperiment> out;
  std::istringstream in(testing::ReadAll(list));
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    FixtureExperiment e;
    std::string bundle, flag;
    if (!(words >> e.name >> bundle)) continue;
    e.bundle = kRepository / bundle;
    e.open = (words >> flag) && flag == "open";
    out.push_back(e);
  }
  return out;
}

class MigrationBackupTest : public testing::StoreTest {
 protected:
  // db_file() holding "old", taken back to the tables of schema 3 (no live rows) with its rows.
  void MakeSchema3() {
    {
      auto store = OpenStore();
      ASSERT_NE(store, nullptr);
      ASSERT_TRUE(store->Import(MakeExperiment("old")).ok());
    }
    ExecRaw(db_file(),
            "ALTER TABLE experiments DROP COLUMN live; ALTER TABLE experiments DROP COLUMN live_late_window_s; "
            "DROP TABLE live_rows; DELETE FROM schema_version WHERE version = 4");
  }
  int Newest() {
    testing::TempDir scratch("newest");
    auto store = ExperimentStore::Open(scratch.path() / "n.db");
    return store.ok() ? (*store)->schema_version() : -1;
  }
};

TEST_F(MigrationBackupTest, EveryFixtureMigratesToTheNewestSchemaWithTheValuesOfAFreshImport) {
  const int newest = Newest();
  int fixtures = 0;
  for (const auto& entry : fs::directory_iterator(kFixtures)) {
    if (entry.path().extension() != ".db") continue;
    ++fixtures;
    SCOPED_TRACE(entry.path().string());
    const fs::path db = dir_.path() / entry.path().filename();
    fs::copy_file(entry.path(), db);
    const int stored = std::stoi(QueryText(db, "SELECT MAX(version) FROM schema_version"));
    auto store = ExperimentStore::Open(db);
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    EXPECT_EQ((*store)->schema_version(), newest);
    const fs::path bak = MigrationBackupPath(db, stored);
    EXPECT_EQ((*store)->migration_backup().has_value(), stored < newest);
    EXPECT_EQ(fs::exists(bak), stored < newest);
    if (stored < newest) {
      EXPECT_EQ(QueryText(bak, "SELECT MAX(version) FROM schema_version"), std::to_string(stored));
    }
    EXPECT_EQ(QueryText(db, "PRAGMA integrity_check"), "ok");
    std::cout << "[fixture] " << entry.path().filename().string() << ": schema " << stored << " -> "
              << (*store)->schema_version() << ", backup before migrating: "
              << ((*store)->migration_backup() ? (*store)->migration_backup()->file.filename().string() : "none")
              << "\n";

    fs::path list = entry.path();
    const auto expected = ReadBundleList(list.replace_extension(".bundles"));
    ASSERT_FALSE(expected.empty());
    auto listed = (*store)->List();
    ASSERT_TRUE(listed.ok()) << listed.status().ToString();
    EXPECT_EQ(listed->size(), expected.size());
    for (const FixtureExperiment& e : expected) {
      SCOPED_TRACE(e.name);
      auto fresh = import::ReadBundle(e.bundle);
      ASSERT_TRUE(fresh.ok()) << fresh.status().ToString();
      fresh->info.name = e.name;
      auto stored_experiment = (*store)->Load(e.name);
      ASSERT_TRUE(stored_experiment.ok()) << stored_experiment.status().ToString();
      testing::ExpectSameExperiment(*fresh, *stored_experiment);
      auto live = (*store)->Live(e.name);
      ASSERT_TRUE(live.ok());
      EXPECT_EQ(live->live, e.open);
    }
  }
  EXPECT_GE(fixtures, 1) << "no fixture in " << kFixtures;
}

TEST_F(MigrationBackupTest, AnOlderSchemaIsBackedUpAsItWasBeforeItsMigration) {
  MakeSchema3();
  const std::string dump = testing::Dump(db_file());
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  const auto& backup = store->migration_backup();
  ASSERT_TRUE(backup.has_value());
  EXPECT_EQ(backup->file, dir_.path() / "store.db.schema-3.bak");
  EXPECT_EQ(backup->from_version, 3);
  EXPECT_EQ(backup->to_version, store->schema_version());
  EXPECT_EQ(backup->bytes, fs::file_size(backup->file));
  EXPECT_EQ(testing::Dump(backup->file), dump);  // schema 3's tables and rows, as they were
  EXPECT_EQ(QueryText(backup->file, "PRAGMA integrity_check"), "ok");
  auto loaded = store->Load("old");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(MakeExperiment("old"), *loaded);
}

TEST_F(MigrationBackupTest, NoBackupWhenNoMigrationIsPending) {
  for (int open = 0; open < 2; ++open) {  // made new, then opened again
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    EXPECT_FALSE(store->migration_backup().has_value());
  }
  for (const auto& entry : fs::directory_iterator(dir_.path()))
    EXPECT_FALSE(Contains(entry.path().filename().string(), ".bak")) << entry.path();
}

TEST_F(MigrationBackupTest, ANewerSchemaIsRefusedNamingTheFileBothVersionsAndWhatToDo) {
  { ASSERT_NE(OpenStore(), nullptr); }
  ExecRaw(db_file(), "INSERT INTO schema_version (version, applied_at) VALUES (99, 0)");
  auto refused = ExperimentStore::Open(db_file());
  ASSERT_FALSE(refused.ok());
  const std::string m = refused.status().message();
  EXPECT_TRUE(Contains(m, "database '" + db_file().string() + "' has schema version 99")) << m;
  EXPECT_TRUE(Contains(m, "newer than this build of tunnelsight knows (" + std::to_string(Newest()) + ")")) << m;
  EXPECT_TRUE(Contains(m, "use a newer tunnelsight")) << m;
  EXPECT_FALSE(fs::exists(MigrationBackupPath(db_file(), 99)));
}

TEST_F(MigrationBackupTest, NoMigrationRunsWhenItsBackupCannotBeMade) {
  MakeSchema3();
  // Another opener writing the same backup: this one must not migrate without its own.
  const fs::path partial = dir_.path() / "store.db.schema-3.bak.partial";
  const int fd = ::open(partial.c_str(), O_RDWR | O_CREAT, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  auto refused = ExperimentStore::Open(db_file());
  ::close(fd);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(
      Contains(refused.status().message(), "not migrating database '" + db_file().string() + "' from schema 3 to"))
      << refused.status().message();
  EXPECT_EQ(QueryText(db_file(), "SELECT MAX(version) FROM schema_version"), "3");
  auto later = OpenStore();  // the way clear again
  ASSERT_NE(later, nullptr);
  EXPECT_TRUE(later->migration_backup().has_value());
}

}  // namespace
}  // namespace ts::store
