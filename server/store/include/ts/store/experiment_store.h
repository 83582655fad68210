// The experiment store: experiments, their sensors and one compact series per sensor in one SQLite
// file (schema and migrations in db/). Opening applies pending migrations and turns on WAL mode.
//
// Thread-safety: every method may be called from any thread; calls are serialised on the one
// connection the store owns. SQLite blocks, so callers on network threads must post to a worker.
// Failure: methods return Status/Result; a failed Import leaves the database exactly as it was.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::store {

struct ExperimentSummary {
  std::string name;
  std::string title;
  std::string scale;         // "full" or "model"
  int sensor_count = 0;
  double start_time_s = 0;   // first sample time of any sensor
  double end_time_s = 0;     // last sample time of any sensor
  std::int64_t imported_at_unix_s = 0;
};

class ExperimentStore {
 public:
  // Opens (creating if missing) the database at `db_file` and migrates it to the newest schema.
  static Result<std::unique_ptr<ExperimentStore>> Open(const std::filesystem::path& db_file);

  virtual ~ExperimentStore() = default;
  ExperimentStore(const ExperimentStore&) = delete;
  ExperimentStore& operator=(const ExperimentStore&) = delete;

  // Stores `experiment` in one transaction. kAlreadyExists when the name is taken.
  virtual Status Import(const core::Experiment& experiment) = 0;
  // Stores `experiment` in place of the one of the same name (or as new when there is none), in one
  // transaction: afterwards the database holds either the old experiment or the new one, whole.
  virtual Status Replace(const core::Experiment& experiment) = 0;
  // Every stored experiment, ordered by name.
  virtual Result<std::vector<ExperimentSummary>> List() const = 0;
  // The whole experiment, series included. kNotFound for an unknown name.
  virtual Result<core::Experiment> Load(std::string_view name) const = 0;
  // kNotFound for an unknown name.
  virtual Status Delete(std::string_view name) = 0;
  // The schema version after migration (the newest migration's number).
  virtual int schema_version() const = 0;

 protected:
  ExperimentStore() = default;
};

}  // namespace ts::store
