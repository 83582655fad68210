// SqliteExperimentStore: the ExperimentStore on one SQLite file (schema in db/migrations).
//
// Thread-safety: the store owns exactly one connection; a std::mutex serialises every call on it,
// so any thread may call any method, and a long Load or Import makes the others wait. Other
// processes may open the same file: WAL mode lets readers run beside one writer, and busy_timeout
// makes a second writer wait rather than fail at once; an exclusive opener (the server) holds
// "<file>.lock", so a second exclusive opener is refused rather than serve stale caches.
// A full disk: a reserve file ("<file>.reserve") is given up when a Delete fails for want of space.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "side_files.h"
#include "sqlite.h"
#include "ts/mutex.h"
#include "ts/store/experiment_store.h"

namespace ts::store {

class SqliteExperimentStore final : public ExperimentStore {
 public:
  // How long a call waits for another process's write lock before failing with kIoError.
  static constexpr int kBusyTimeoutMs = 5000;

  // Opens `db_file` (creating a missing one whole: made and migrated under a temporary name, then
  // linked into place), checks that it is a tunnelsight database, turns on foreign keys, WAL mode
  // and busy_timeout, backs an older schema up ("<file>.schema-N.bak") and applies pending
  // migrations. Errors name the file: not a database, empty (unless options.create_in_empty_file),
  // someone else's tables, cannot be opened, newer schema, locked by another exclusive opener, a
  // backup before migrating that could not be made.
  static Result<std::unique_ptr<ExperimentStore>> Open(const std::filesystem::path& db_file,
                                                       const OpenOptions& options = {});

  Status Import(const core::Experiment& experiment) override;
  Status Replace(const core::Experiment& experiment) override;
  Result<ImportedExperiment> ImportFrom(ExperimentSource& source, IfExists if_exists) override;
  Result<std::vector<ExperimentSummary>> List() const override;
  Result<core::Experiment> Load(std::string_view name) const override;
  Status Delete(std::string_view name) override;
  Status CreateLive(const core::Experiment& experiment, double late_window_s) override;
  Result<LiveAppended> AppendLive(std::string_view name, const LiveRows& rows) override;
  Result<LiveStatus> Live(std::string_view name) const override;
  Result<ImportedExperiment> CloseLive(std::string_view name) override;
  int schema_version() const override { return schema_version_; }
  const std::optional<MigrationBackup>& migration_backup() const override { return migration_backup_; }

 private:
  SqliteExperimentStore(sqlite::Connection db, int schema_version, std::filesystem::path file, ExclusiveLock lock,
                        std::uint64_t reserve_bytes, std::optional<MigrationBackup> migration_backup)
      : lock_(std::move(lock)),
        db_(std::move(db)),
        schema_version_(schema_version),
        file_(std::move(file)),
        reserve_bytes_(reserve_bytes),
        migration_backup_(std::move(migration_backup)) {}

  // AppendLive's transaction (the caller sets synchronous around it).
  Result<LiveAppended> AppendLiveLocked(std::string_view name, const LiveRows& rows, const std::string& context)
      REQUIRES(mutex_);
  // Runs the DELETE of experiment `name`; kNotFound when there is none.
  Status DeleteOnce(std::string_view name) REQUIRES(mutex_);

  ExclusiveLock lock_;  // declared before db_: released only after the connection has closed
  // Reads change no data but do use (and so mutate) the connection; both are guarded by mutex_.
  mutable ts::Mutex mutex_;
  mutable sqlite::Connection db_ GUARDED_BY(mutex_);
  const int schema_version_;  // fixed once opened
  const std::filesystem::path file_;
  const std::uint64_t reserve_bytes_;  // 0 for ":memory:" or when no reserve was asked for
  const std::optional<MigrationBackup> migration_backup_;
};

}  // namespace ts::store
