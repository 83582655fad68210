#include "sqlite_experiment_store.h"

#include <chrono>
#include <string>

#include "migrate.h"
#include "read_experiment.h"
#include "write_experiment.h"

namespace ts::store {
namespace {

using sqlite::Transaction;

std::int64_t UnixNow() {
  return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// WAL lets readers (other processes, tools) run beside the one writer; it is a property of the file
// and stays on once set. An in-memory database has no WAL and reports "memory".
Status UseWal(sqlite::Connection& db, const std::filesystem::path& file, const std::string& context) {
  auto stmt = db.Prepare("PRAGMA journal_mode = WAL", context + ": turning on WAL mode");
  if (!stmt.ok()) return stmt.status();
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  const std::string mode = *row ? stmt->Text(0) : std::string();
  if (mode == "wal" || (mode == "memory" && file == ":memory:")) return Status::Ok();
  return Status::IoError(context + ": WAL mode could not be turned on (journal_mode is '" + mode + "')");
}

}  // namespace

Result<std::unique_ptr<ExperimentStore>> ExperimentStore::Open(const std::filesystem::path& db_file) {
  return SqliteExperimentStore::Open(db_file);
}

Result<std::unique_ptr<ExperimentStore>> SqliteExperimentStore::Open(const std::filesystem::path& db_file) {
  auto db = sqlite::Connection::Open(db_file);
  if (!db.ok()) return db.status();
  const std::string context = "opening database '" + db_file.string() + "'";
  sqlite3_busy_timeout(db->get(), kBusyTimeoutMs);
  // Foreign keys (and so ON DELETE CASCADE) are off by default in SQLite, per connection.
  TS_RETURN_IF_ERROR(db->Exec("PRAGMA foreign_keys = ON", context + ": turning on foreign keys"));
  // The first statement that reads the file: a file that is not a database fails here.
  TS_RETURN_IF_ERROR(UseWal(*db, db_file, context));
  // In WAL mode NORMAL stays consistent on power loss and only risks the last commits.
  TS_RETURN_IF_ERROR(db->Exec("PRAGMA synchronous = NORMAL", context + ": setting synchronous"));
  auto version = Migrate(*db, db_file);
  if (!version.ok()) return version.status();
  return std::unique_ptr<ExperimentStore>(new SqliteExperimentStore(std::move(*db), *version));
}

Status SqliteExperimentStore::Import(const core::Experiment& experiment) {
  TS_RETURN_IF_ERROR(CheckImportable(experiment));
  std::lock_guard lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite,
                               "importing experiment '" + experiment.info.name + "'");
  if (!tx.ok()) return tx.status();
  // On any error `tx` rolls back as it goes out of scope: the database is left as it was.
  TS_RETURN_IF_ERROR(InsertExperiment(db_, experiment, UnixNow()));
  return tx->Commit();
}

Status SqliteExperimentStore::Replace(const core::Experiment& experiment) {
  TS_RETURN_IF_ERROR(CheckImportable(experiment));
  std::lock_guard lock(mutex_);
  const std::string what = "replacing experiment '" + experiment.info.name + "'";
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite, what);
  if (!tx.ok()) return tx.status();
  // The delete cascades to everything the old experiment owns; both steps commit together or not at all.
  auto stmt = db_.Prepare("DELETE FROM experiments WHERE name = ?1", what + " (deleting the old one)");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindText(1, experiment.info.name));
  TS_RETURN_IF_ERROR(stmt->Run());
  TS_RETURN_IF_ERROR(InsertExperiment(db_, experiment, UnixNow()));
  return tx->Commit();
}

Result<std::vector<ExperimentSummary>> SqliteExperimentStore::List() const {
  std::lock_guard lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kRead, "listing experiments");
  if (!tx.ok()) return tx.status();
  auto summaries = ReadSummaries(db_);
  if (!summaries.ok()) return summaries.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return summaries;
}

Result<core::Experiment> SqliteExperimentStore::Load(std::string_view name) const {
  std::lock_guard lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kRead, "loading experiment '" + std::string(name) + "'");
  if (!tx.ok()) return tx.status();
  auto experiment = ReadExperiment(db_, name);
  if (!experiment.ok()) return experiment.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return experiment;
}

Status SqliteExperimentStore::Delete(std::string_view name) {
  std::lock_guard lock(mutex_);
  const std::string quoted = "'" + std::string(name) + "'";
  // One statement, so atomic on its own; foreign keys cascade it to everything the experiment owns.
  auto stmt = db_.Prepare("DELETE FROM experiments WHERE name = ?1", "deleting experiment " + quoted);
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindText(1, name));
  TS_RETURN_IF_ERROR(stmt->Run());
  if (db_.Changes() == 0) return Status::NotFound("no experiment named " + quoted);
  return Status::Ok();
}

}  // namespace ts::store
