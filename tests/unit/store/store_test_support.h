// Helpers for the store tests: a temporary directory per test, experiments built in code (never by
// the importer), a bit-for-bit comparison, and a second, raw SQLite connection to look at (or break)
// what the store wrote.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "ts/core/experiment.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/same_experiment.h"
#include "ts/testing/temp_dir.h"

namespace ts::store::testing {

// The shared helpers (tests/support), under the names these tests use.
using ::ts::testing::ExpectSameExperiment;
using ::ts::testing::ReadAll;
using ::ts::testing::TempDir;
using ::ts::testing::WriteAll;

// The base fixture: a database file in a temporary directory of its own.
class StoreTest : public ::testing::Test {
 protected:
  std::filesystem::path db_file() const { return dir_.path() / "store.db"; }
  // Opens the store on db_file(); fails the test (and returns null) when it cannot.
  std::unique_ptr<ExperimentStore> OpenStore() const {
    auto store = ExperimentStore::Open(db_file());
    EXPECT_TRUE(store.ok()) << store.status().ToString();
    return store.ok() ? std::move(store).value() : nullptr;
  }

  TempDir dir_{"store"};
};

// An experiment with every metadata field set away from its default, `sensors` sensors of
// `samples` samples on one shared time column (sensor 0 on a second one), NaN dropouts at known
// places, and one signal on its own time column.
core::Experiment MakeExperiment(const std::string& name, std::size_t sensors = 6, std::size_t samples = 12);

// A raw SQLite connection of its own on `db_file`, outside the store.
// Every table's schema and every row, in rowid order, blobs in hex: equal dumps mean equal content.
std::string Dump(const std::filesystem::path& db_file);
// The first column of the first row of `sql` as text ("" when there is no row).
std::string QueryText(const std::filesystem::path& db_file, const std::string& sql);
// Runs `sql`; fails the current test when it fails.
void ExecRaw(const std::filesystem::path& db_file, const std::string& sql);
// Makes `db_file` a new SQLite database of another program's (one table, "notes").
void MakeForeignDatabase(const std::filesystem::path& db_file);
// Whether `text` holds `part`.
inline bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A store on db_file() holding MakeExperiment("existing"), and the dump of the file then: what an
// import that fails must leave it as.
class ExistingExperimentTest : public StoreTest {
 protected:
  void SetUp() override {
    store_ = OpenStore();
    ASSERT_NE(store_, nullptr);
    ASSERT_TRUE(store_->Import(MakeExperiment("existing")).ok());
    before_ = Dump(db_file());
  }

  std::unique_ptr<ExperimentStore> store_;
  std::string before_;
};

}  // namespace ts::store::testing
