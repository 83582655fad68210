#include <chrono>
#include <string>

#include "store_test_support.h"

namespace ts::store {
namespace {

using testing::ExecRaw;
using testing::QueryText;

class StoreOpenTest : public testing::StoreTest {
 protected:
  static std::int64_t Now() {
    return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
};

TEST_F(StoreOpenTest, CreatesSchemaAndRecordsEveryMigration) {
  const std::int64_t before = Now();
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  EXPECT_GE(store->schema_version(), 1);
  EXPECT_EQ(QueryText(db_file(), "SELECT MAX(version) FROM schema_version"), std::to_string(store->schema_version()));
  EXPECT_EQ(QueryText(db_file(), "SELECT COUNT(*) FROM schema_version"), std::to_string(store->schema_version()));
  const std::int64_t applied = std::stoll(QueryText(db_file(), "SELECT MIN(applied_at) FROM schema_version"));
  EXPECT_GE(applied, before);
  EXPECT_LE(applied, Now());
  for (const char* table : {"experiments", "ranges", "derivation", "timebases", "sensors", "signals"})
    EXPECT_EQ(QueryText(db_file(), std::string("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = '") +
                                       table + "'"),
              "1")
        << table;
}

TEST_F(StoreOpenTest, ReopeningIsIdempotentAndKeepsData) {
  int version = 0;
  {
    auto store = OpenStore();
    ASSERT_NE(store, nullptr);
    version = store->schema_version();
    ASSERT_TRUE(store->Import(testing::MakeExperiment("kept")).ok());
  }
  const std::string versions = QueryText(db_file(), "SELECT group_concat(version || ':' || applied_at) FROM schema_version");
  auto again = OpenStore();
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->schema_version(), version);
  EXPECT_EQ(QueryText(db_file(), "SELECT group_concat(version || ':' || applied_at) FROM schema_version"), versions);
  auto list = again->List();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ(list->front().name, "kept");
}

TEST_F(StoreOpenTest, TwoStoresOnOneFileOpenTogether) {
  auto first = OpenStore();
  auto second = OpenStore();
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  ASSERT_TRUE(first->Import(testing::MakeExperiment("shared")).ok());
  auto loaded = second->Load("shared");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(testing::MakeExperiment("shared"), *loaded);
}

TEST_F(StoreOpenTest, TurnsOnWalModeInTheFile) {
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(QueryText(db_file(), "PRAGMA journal_mode"), "wal");
}

TEST_F(StoreOpenTest, RefusesDatabaseNewerThanThisBuild) {
  { ASSERT_NE(OpenStore(), nullptr); }
  ExecRaw(db_file(), "INSERT INTO schema_version (version, applied_at) VALUES (999, 0)");
  auto store = ExperimentStore::Open(db_file());
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(store.status().message().find(db_file().string()), std::string::npos) << store.status().message();
  EXPECT_NE(store.status().message().find("999"), std::string::npos) << store.status().message();
  EXPECT_NE(store.status().message().find("newer"), std::string::npos) << store.status().message();
}

TEST_F(StoreOpenTest, RefusesFileThatIsNotADatabaseAndLeavesItAlone) {
  std::string text;
  for (int i = 0; i < 200; ++i) text += "time_s,TC_1\n0.0,19.5\n";
  testing::WriteAll(db_file(), text);
  auto store = ExperimentStore::Open(db_file());
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), StatusCode::kIoError);
  EXPECT_NE(store.status().message().find("'" + db_file().string() + "'"), std::string::npos)
      << store.status().message();
  EXPECT_NE(store.status().message().find("not a database"), std::string::npos) << store.status().message();
  EXPECT_EQ(testing::ReadAll(db_file()), text);
}

TEST_F(StoreOpenTest, MissingDirectoryIsAnErrorNamingTheFile) {
  const auto file = dir_.path() / "no-such-dir" / "store.db";
  auto store = ExperimentStore::Open(file);
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), StatusCode::kIoError);
  EXPECT_NE(store.status().message().find(file.string()), std::string::npos) << store.status().message();
}

}  // namespace
}  // namespace ts::store
