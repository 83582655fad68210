#include "sqlite_experiment_store.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>
#include <system_error>

#include "backup.h"
#include "live_rows.h"
#include "migrate.h"
#include "read_experiment.h"
#include "stream_import.h"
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

// Refuses a file that is an SQLite database but not tunnelsight's: tables, and no schema_version
// among them. One that holds nothing (0 bytes, or a database without a table) passes only when
// `adopt_empty`. Reads only: a refused file is left exactly as it was. The first statement that
// reads the file, so a file that is not a database at all fails here.
Status CheckIdentity(sqlite::Connection& db, const std::filesystem::path& file, bool adopt_empty,
                     const std::string& context) {
  auto stmt = db.Prepare(
      "SELECT COUNT(*), COALESCE(SUM(type = 'table' AND name = 'schema_version'), 0), "
      "COALESCE(group_concat(CASE WHEN type = 'table' THEN name END, ', '), '') FROM sqlite_master",
      context + ": reading its tables");
  if (!stmt.ok()) return stmt.status();
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  const std::int64_t objects = stmt->Int(0);
  const bool ours = stmt->Int(1) > 0;
  if (ours) return Status::Ok();
  if (objects == 0) {
    if (adopt_empty) return Status::Ok();
    return Status::InvalidArgument("database '" + file.string() +
                                   "' is an empty file, not a tunnelsight database: refusing to make it one "
                                   "(remove it, or ask for a new database: tunnelsight-server --create-db)");
  }
  std::string tables = stmt->Text(2);
  if (tables.size() > 200) tables = tables.substr(0, 200) + " ...";
  return Status::InvalidArgument("database '" + file.string() +
                                 "' is an SQLite database but not a tunnelsight one (no schema_version table; "
                                 "its tables: " + tables + "): refusing to open it");
}

struct Prepared {
  int version = 0;
  std::optional<MigrationBackup> backup;  // made before migrating an older schema
};

// A database of an older schema is copied whole (backup.h) before its first pending migration, as
// "<file>.schema-N.bak": an upgrade that goes wrong never costs the data. A copy that cannot be made
// (a full disk, a damaged database) stops the migration.
Result<std::optional<MigrationBackup>> BackUpBeforeMigrating(sqlite::Connection& db,
                                                             const std::filesystem::path& file) {
  auto stored = StoredSchemaVersion(db, file);
  if (!stored.ok()) return stored.status();
  const int newest = NewestSchemaVersion();
  if (*stored <= 0 || *stored >= newest) return std::optional<MigrationBackup>();
  const std::filesystem::path out = MigrationBackupPath(file, *stored);
  auto report = WriteBackup(db, file, out, /*replace_existing=*/true);
  if (!report.ok())
    return Status(report.status().code(), "not migrating database '" + file.string() + "' from schema " +
                                              std::to_string(*stored) + " to " + std::to_string(newest) +
                                              ": its backup '" + out.string() +
                                              "' failed: " + report.status().message());
  return std::optional<MigrationBackup>(MigrationBackup{out, *stored, newest, report->bytes});
}

// Sets up `db` on `file` and migrates it: foreign keys, identity, WAL, synchronous, a backup when
// migrations are pending, migrations.
Result<Prepared> Prepare(sqlite::Connection& db, const std::filesystem::path& file, bool adopt_empty) {
  const std::string context = "opening database '" + file.string() + "'";
  sqlite3_busy_timeout(db.get(), SqliteExperimentStore::kBusyTimeoutMs);
  // Foreign keys (and so ON DELETE CASCADE) are off by default in SQLite, per connection.
  TS_RETURN_IF_ERROR(db.Exec("PRAGMA foreign_keys = ON", context + ": turning on foreign keys"));
  if (file != ":memory:") TS_RETURN_IF_ERROR(CheckIdentity(db, file, adopt_empty, context));
  TS_RETURN_IF_ERROR(UseWal(db, file, context));
  // In WAL mode NORMAL stays consistent on power loss and only risks the last commits.
  TS_RETURN_IF_ERROR(db.Exec("PRAGMA synchronous = NORMAL", context + ": setting synchronous"));
  // Some builds of SQLite (Debian's) default to secure_delete = ON, which overwrites every freed
  // page with zeros: a delete then writes as many bytes as it frees, and cannot run on a full disk.
  // FAST zeroes only what is written anyway; freed pages are reused by later imports.
  TS_RETURN_IF_ERROR(db.Exec("PRAGMA secure_delete = FAST", context + ": setting secure_delete"));
  Prepared out;
  if (file != ":memory:") {
    auto backup = BackUpBeforeMigrating(db, file);
    if (!backup.ok()) return backup.status();
    out.backup = std::move(*backup);
  }
  auto version = Migrate(db, file);
  if (!version.ok()) return version.status();
  out.version = *version;
  return out;
}

// Makes the missing `file` a whole, migrated database: built under a temporary name beside it and
// linked into place, so no other opener ever sees it empty or half made. Another process that
// created it first wins; its database is then opened as any existing one.
Status CreateWhole(const std::filesystem::path& file) {
  const std::string context = "creating database '" + file.string() + "'";
  std::string pattern = file.string() + ".new-XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return Status::IoError(context + ": " + std::error_code(errno, std::generic_category()).message());
  ::close(fd);
  const std::filesystem::path temp(pattern);
  auto remove_temp = [&temp] {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  };
  {
    auto db = sqlite::Connection::Open(temp);
    if (!db.ok()) {
      remove_temp();
      return db.status();
    }
    auto version = Prepare(*db, temp, /*adopt_empty=*/true);
    if (!version.ok()) {
      remove_temp();
      return Status(version.status().code(), context + ": " + version.status().message());
    }
  }  // closing the last connection checkpoints the WAL into the file and removes it
  const int linked = ::link(temp.c_str(), file.c_str());
  const int error = errno;
  remove_temp();
  if (linked != 0 && error != EEXIST)
    return Status::IoError(context + ": " + std::error_code(error, std::generic_category()).message());
  return Status::Ok();
}

bool IsFull(sqlite::Connection& db) { return (sqlite3_extended_errcode(db.get()) & 0xff) == SQLITE_FULL; }

}  // namespace

Result<std::unique_ptr<ExperimentStore>> ExperimentStore::Open(const std::filesystem::path& db_file,
                                                               const OpenOptions& options) {
  return SqliteExperimentStore::Open(db_file, options);
}

Result<std::unique_ptr<ExperimentStore>> SqliteExperimentStore::Open(const std::filesystem::path& db_file,
                                                                     const OpenOptions& options) {
  const bool in_memory = db_file == ":memory:";
  ExclusiveLock lock;
  if (options.exclusive && !in_memory) {
    auto taken = ExclusiveLock::Take(db_file);
    if (!taken.ok()) return taken.status();
    lock = std::move(taken).value();
  }
  std::error_code ec;
  if (!in_memory && !std::filesystem::exists(std::filesystem::symlink_status(db_file, ec))) {
    TS_RETURN_IF_ERROR(CreateWhole(db_file));
  }
  auto db = sqlite::Connection::Open(db_file);
  if (!db.ok()) return db.status();
  auto prepared = Prepare(*db, db_file, options.create_in_empty_file);
  if (!prepared.ok()) return prepared.status();
  const std::uint64_t reserve = in_memory ? 0 : options.reserve_bytes;
  // Best effort: on a disk already full there is no reserve, and Delete does what it can without.
  (void)EnsureReserve(db_file, reserve);
  return std::unique_ptr<ExperimentStore>(new SqliteExperimentStore(
      std::move(*db), prepared->version, db_file, std::move(lock), reserve, std::move(prepared->backup)));
}

Status SqliteExperimentStore::Import(const core::Experiment& experiment) {
  TS_RETURN_IF_ERROR(CheckImportable(experiment));
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite,
                               "importing experiment '" + experiment.info.name + "'");
  if (!tx.ok()) return tx.status();
  // On any error `tx` rolls back as it goes out of scope: the database is left as it was.
  TS_RETURN_IF_ERROR(InsertExperiment(db_, experiment, UnixNow()));
  return tx->Commit();
}

Status SqliteExperimentStore::Replace(const core::Experiment& experiment) {
  TS_RETURN_IF_ERROR(CheckImportable(experiment));
  ts::MutexLock lock(mutex_);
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

Result<ImportedExperiment> SqliteExperimentStore::ImportFrom(ExperimentSource& source, IfExists if_exists) {
  const std::string& name = source.info().name;
  const std::string context = "importing experiment '" + name + "'";
  // The first reading needs no database: neither other calls nor other processes' writes wait for it.
  auto checked = CheckSource(source);
  if (!checked.ok()) return checked.status();

  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite, context);
  if (!tx.ok()) return tx.status();
  // On any error `tx` rolls back as it goes out of scope: the database is left as it was.
  auto taken = NameTaken(db_, name, context);
  if (!taken.ok()) return taken.status();
  if (*taken) {
    if (if_exists == IfExists::kRefuse) return Status::AlreadyExists("experiment '" + name + "' already exists");
    // The delete cascades to everything the old experiment owns, and commits with the new one or not at all.
    auto stmt = db_.Prepare("DELETE FROM experiments WHERE name = ?1", context + " (deleting the one stored before)");
    if (!stmt.ok()) return stmt.status();
    TS_RETURN_IF_ERROR(stmt->BindText(1, name));
    TS_RETURN_IF_ERROR(stmt->Run());
  }
  auto imported = InsertStreamed(db_, source, *checked, UnixNow(), context);
  if (!imported.ok()) return imported.status();
  imported->replaced = *taken;
  TS_RETURN_IF_ERROR(tx->Commit());
  return imported;
}

Result<std::vector<ExperimentSummary>> SqliteExperimentStore::List() const {
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kRead, "listing experiments");
  if (!tx.ok()) return tx.status();
  auto summaries = ReadSummaries(db_);
  if (!summaries.ok()) return summaries.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return summaries;
}

Result<core::Experiment> SqliteExperimentStore::Load(std::string_view name) const {
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kRead, "loading experiment '" + std::string(name) + "'");
  if (!tx.ok()) return tx.status();
  auto experiment = ReadExperiment(db_, name);
  if (!experiment.ok()) return experiment.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return experiment;
}

Status SqliteExperimentStore::Delete(std::string_view name) {
  ts::MutexLock lock(mutex_);
  Status st = DeleteOnce(name);
  // A full disk: the WAL could not grow. Give the reserve back to the file system and try again;
  // a delete writes only the pages that list its rows (the freed ones go on SQLite's free list).
  if (!st.ok() && reserve_bytes_ > 0 && IsFull(db_) && ReleaseReserve(file_)) st = DeleteOnce(name);
  // Made again for the next time where there is room (the freed pages stay in the file, for the
  // next import; the reserve needs room on the file system).
  if (st.ok()) (void)EnsureReserve(file_, reserve_bytes_);
  return st;
}

Status SqliteExperimentStore::CreateLive(const core::Experiment& experiment, double late_window_s) {
  TS_RETURN_IF_ERROR(CheckImportable(experiment));
  for (const core::Sensor& s : experiment.sensors) {
    if (!s.series.times_s.empty())
      return Status::InvalidArgument("a live experiment starts without readings: sensor '" + s.id + "' has samples");
  }
  for (const core::Signal& s : experiment.signals) {
    if (!s.series.times_s.empty())
      return Status::InvalidArgument("a live experiment starts without readings: signal '" + s.name + "' has samples");
  }
  const std::string context = "creating live experiment '" + experiment.info.name + "'";
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite, context);
  if (!tx.ok()) return tx.status();
  TS_RETURN_IF_ERROR(InsertExperiment(db_, experiment, UnixNow()));
  auto record = ReadLiveRecord(db_, experiment.info.name);
  if (!record.ok()) return record.status();
  TS_RETURN_IF_ERROR(MarkLive(db_, record->id, true, late_window_s, context));
  return tx->Commit();
}

Result<LiveAppended> SqliteExperimentStore::AppendLive(std::string_view name, const LiveRows& rows) {
  const std::string context = "appending to experiment '" + std::string(name) + "'";
  ts::MutexLock lock(mutex_);
  // An acknowledged append must survive a power cut too, not only a killed process: FULL syncs the
  // WAL at each commit (NORMAL, kept for imports, may lose the last commits on power loss).
  TS_RETURN_IF_ERROR(db_.Exec("PRAGMA synchronous = FULL", context + ": setting synchronous"));
  Result<LiveAppended> out = AppendLiveLocked(name, rows, context);
  TS_RETURN_IF_ERROR(db_.Exec("PRAGMA synchronous = NORMAL", context + ": setting synchronous"));
  return out;
}

Result<LiveAppended> SqliteExperimentStore::AppendLiveLocked(std::string_view name, const LiveRows& rows,
                                                             const std::string& context) {
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite, context);
  if (!tx.ok()) return tx.status();
  auto record = ReadLiveRecord(db_, name);
  if (!record.ok()) return record.status();
  auto appended = AppendRows(db_, name, *record, rows);
  if (!appended.ok()) return appended.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return appended;
}

Result<LiveStatus> SqliteExperimentStore::Live(std::string_view name) const {
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kRead, "reading experiment '" + std::string(name) + "'");
  if (!tx.ok()) return tx.status();
  auto record = ReadLiveRecord(db_, name);
  if (!record.ok()) return record.status();
  TS_RETURN_IF_ERROR(tx->Commit());
  return record->status;
}

Result<ImportedExperiment> SqliteExperimentStore::CloseLive(std::string_view name) {
  const std::string context = "closing live experiment '" + std::string(name) + "'";
  ts::MutexLock lock(mutex_);
  auto tx = Transaction::Begin(db_, Transaction::Mode::kWrite, context);
  if (!tx.ok()) return tx.status();
  auto record = ReadLiveRecord(db_, name);
  if (!record.ok()) return record.status();
  if (!record->status.live)
    return Status::InvalidArgument("experiment '" + std::string(name) + "' is not live: it was imported or closed");
  auto experiment = ReadExperiment(db_, name);
  if (!experiment.ok()) return experiment.status();
  // Stored again as an import of the same rows would store it: the old row and everything it owns
  // go (the live rows by cascade), and the new one is written whole, in this one transaction.
  auto imported_at = db_.Prepare("SELECT imported_at FROM experiments WHERE id = ?1", context);
  if (!imported_at.ok()) return imported_at.status();
  TS_RETURN_IF_ERROR(imported_at->BindInt(1, record->id));
  auto row = imported_at->Step();
  if (!row.ok()) return row.status();
  const std::int64_t created = imported_at->Int(0);
  imported_at->Reset();
  TS_RETURN_IF_ERROR(DeleteLiveRows(db_, record->id, context));
  auto remove = db_.Prepare("DELETE FROM experiments WHERE id = ?1", context + " (removing the live record)");
  if (!remove.ok()) return remove.status();
  TS_RETURN_IF_ERROR(remove->BindInt(1, record->id));
  TS_RETURN_IF_ERROR(remove->Run());
  TS_RETURN_IF_ERROR(InsertExperiment(db_, *experiment, created));
  TS_RETURN_IF_ERROR(tx->Commit());
  ImportedExperiment out;
  out.name = experiment->info.name;
  out.sensor_count = experiment->sensors.size();
  for (const core::Sensor& s : experiment->sensors) out.sample_count += s.series.times_s.size();
  const core::Range span = core::RecordSpan(*experiment);
  out.start_time_s = span.min;
  out.end_time_s = span.max;
  return out;
}

Status SqliteExperimentStore::DeleteOnce(std::string_view name) {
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
