// SqliteExperimentStore: the ExperimentStore on one SQLite file (schema in db/migrations).
//
// Thread-safety: the store owns exactly one connection; a std::mutex serialises every call on it,
// so any thread may call any method, and a long Load or Import makes the others wait. Other
// processes may open the same file: WAL mode lets readers run beside one writer, and busy_timeout
// makes a second writer wait rather than fail at once.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

#include "sqlite.h"
#include "ts/store/experiment_store.h"

namespace ts::store {

class SqliteExperimentStore final : public ExperimentStore {
 public:
  // How long a call waits for another process's write lock before failing with kIoError.
  static constexpr int kBusyTimeoutMs = 5000;

  // Opens `db_file` (creating it if missing), turns on foreign keys, WAL mode and busy_timeout, and
  // applies pending migrations. Errors name the file: not a database, cannot be opened, newer schema.
  static Result<std::unique_ptr<ExperimentStore>> Open(const std::filesystem::path& db_file);

  Status Import(const core::Experiment& experiment) override;
  Status Replace(const core::Experiment& experiment) override;
  Result<std::vector<ExperimentSummary>> List() const override;
  Result<core::Experiment> Load(std::string_view name) const override;
  Status Delete(std::string_view name) override;
  int schema_version() const override { return schema_version_; }

 private:
  SqliteExperimentStore(sqlite::Connection db, int schema_version)
      : db_(std::move(db)), schema_version_(schema_version) {}

  // Reads change no data but do use (and so mutate) the connection; both are guarded by mutex_.
  mutable std::mutex mutex_;
  mutable sqlite::Connection db_;
  const int schema_version_;  // fixed once opened
};

}  // namespace ts::store
