// The experiment store: experiments, their sensors and one compact series per sensor in one SQLite
// file (schema and migrations in db/). Opening applies pending migrations and turns on WAL mode.
//
// Thread-safety: every method may be called from any thread; calls are serialised on the one
// connection the store owns. SQLite blocks, so callers on network threads must post to a worker.
// Failure: methods return Status/Result; a failed Import leaves the database exactly as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"
#include "ts/store/experiment_source.h"

namespace ts::store {

struct ExperimentSummary {
  std::string name;
  std::string title;
  std::string scale;         // "full" or "model"
  int sensor_count = 0;
  double start_time_s = 0;   // first sample time of any sensor
  double end_time_s = 0;     // last sample time of any sensor
  std::int64_t imported_at_unix_s = 0;
  double ignition_s = 0;  // experiment time of ignition ([fire] ignition_s, else start_time_s)
  bool live = false;      // still being recorded (CreateLive): end_time_s is the newest row so far
};

// The two tables of rows a live experiment grows by: its readings (a column per sensor, in the
// experiment's sensor order) and its signals (a column per signal named at creation).
enum class LiveTable { kReadings = 0, kSignals = 1 };

// Where a live experiment stands (docs/store.md, "Live experiments").
struct LiveStatus {
  bool live = false;  // false: an ordinary experiment (the rest is then zero)
  double late_window_s = 0;
  struct Table {
    std::int64_t rows = 0;
    double until_s = 0;  // the newest row's time; 0 without rows
  };
  Table readings, signals;
};

// Rows for one table of a live experiment, each with every column of the table (row-major:
// values[r * columns + c], NaN where missing). `source` and `first_line` name the rows in errors
// ("readings.csv:14: column TC_1: ..."): row r is line first_line + r.
struct LiveRows {
  LiveTable table = LiveTable::kReadings;
  std::vector<double> times_s;
  std::vector<float> values;
  std::vector<std::string> column_names;  // the table's columns, for errors
  std::string source = "batch";
  std::int64_t first_line = 1;
};

struct LiveAppended {
  int appended = 0;
  int duplicates = 0;
  LiveStatus::Table table;         // the table after the append
  double earliest_appended_s = 0;  // the earliest time stored by this append (when appended > 0)
};

// What ImportFrom does when an experiment of the same name is stored already.
enum class IfExists {
  kRefuse,   // kAlreadyExists, nothing changed
  kReplace,  // the stored one is deleted and the new one stored, in the one transaction
};

// What ImportFrom stored.
struct ImportedExperiment {
  std::string name;
  std::size_t sensor_count = 0;
  std::size_t sample_count = 0;  // over every sensor, missing samples included
  double start_time_s = 0;       // first and last sample time of any sensor; 0, 0 without samples
  double end_time_s = 0;
  bool replaced = false;         // an experiment of that name was stored before (IfExists::kReplace)
};

// How Open treats the file (docs/store.md, "Opening").
struct OpenOptions {
  // A missing file is always created (as a whole new database, never seen half made). An existing
  // file that holds no database yet (0 bytes, or SQLite without a single table) is made one only
  // when this is true; otherwise Open refuses it. A file holding other tables than tunnelsight's
  // is always refused.
  bool create_in_empty_file = false;
  // Holds an exclusive lock on "<file>.lock" while the store lives: a second exclusive Open of the
  // file, in any process, is refused (kUnavailable). Others (the CLI's local mode) do not take it.
  bool exclusive = false;
  // Bytes of disk held back in "<file>.reserve" and given up when a Delete finds the disk full, so
  // that the delete goes through. 0: no reserve.
  std::uint64_t reserve_bytes = 4u << 20;
};

// The copy Open made of a database of an older schema before migrating it (docs/store.md,
// "Upgrades").
struct MigrationBackup {
  std::filesystem::path file;  // "<db_file>.schema-N.bak" (ts/store/backup.h, MigrationBackupPath)
  int from_version = 0;        // N: the schema the database held
  int to_version = 0;          // the schema it was migrated to
  std::uint64_t bytes = 0;     // the copy's size
};

class ExperimentStore {
 public:
  // Opens (creating if missing) the database at `db_file` and migrates it to the newest schema,
  // after a backup of the file as it was when migrations are pending (migration_backup(); no
  // migration runs when that backup fails). Refused, naming the file: an empty existing file
  // (unless options.create_in_empty_file), a database that is not tunnelsight's, one another
  // exclusive opener holds (options.exclusive).
  static Result<std::unique_ptr<ExperimentStore>> Open(const std::filesystem::path& db_file,
                                                       const OpenOptions& options = {});

  virtual ~ExperimentStore() = default;
  ExperimentStore(const ExperimentStore&) = delete;
  ExperimentStore& operator=(const ExperimentStore&) = delete;

  // Stores `experiment` in one transaction. kAlreadyExists when the name is taken.
  virtual Status Import(const core::Experiment& experiment) = 0;
  // Stores `experiment` in place of the one of the same name (or as new when there is none), in one
  // transaction: afterwards the database holds either the old experiment or the new one, whole.
  virtual Status Replace(const core::Experiment& experiment) = 0;
  // Stores the experiment `source` hands out, in one transaction, holding a batch of rows at a
  // time (docs/store.md, "Imports in bounded memory"): the stored rows are those Import would
  // store for the same experiment. The source is read through once before the write transaction
  // (its errors come first, then kAlreadyExists under IfExists::kRefuse) and once inside it; a
  // source that hands out other rows the second time is refused (kIoError). On any error the
  // database is left as it was.
  virtual Result<ImportedExperiment> ImportFrom(ExperimentSource& source, IfExists if_exists) = 0;
  // Every stored experiment, ordered by name.
  virtual Result<std::vector<ExperimentSummary>> List() const = 0;
  // The whole experiment, series included. kNotFound for an unknown name; kIoError naming the
  // experiment and sensor when a stored series fails its checksum (never the damaged numbers).
  virtual Result<core::Experiment> Load(std::string_view name) const = 0;
  // kNotFound for an unknown name. Works on a full disk: the reserve is given up for it.
  virtual Status Delete(std::string_view name) = 0;
  // Live experiments (docs/store.md, "Live experiments").
  // Stores `experiment` (its series all empty; signals name the signal columns) marked live, with
  // rows allowed `late_window_s` behind the newest. kAlreadyExists when the name is taken;
  // kInvalidArgument when a series is not empty.
  virtual Status CreateLive(const core::Experiment& experiment, double late_window_s) = 0;
  // Appends rows in one transaction, committed (durably: synchronous FULL) before it returns; all
  // or nothing. A row at a stored time with the same values (bit for bit, NaN equal to NaN) is
  // dropped as a duplicate; with other values it is refused, as is a row more than the late window
  // behind the table's newest row stored before this batch, naming source:line and the time. kNotFound for an unknown
  // name, kInvalidArgument for an experiment that is not live or rows of the wrong width.
  virtual Result<LiveAppended> AppendLive(std::string_view name, const LiveRows& rows) = 0;
  // Where the experiment stands; kNotFound for an unknown name.
  virtual Result<LiveStatus> Live(std::string_view name) const = 0;
  // Ends a live experiment: in one transaction its rows become the series an import of the same
  // data stores, and it is no longer live. kInvalidArgument when it is not live.
  virtual Result<ImportedExperiment> CloseLive(std::string_view name) = 0;

  // The schema version after migration (the newest migration's number).
  virtual int schema_version() const = 0;
  // The backup Open made before migrating this database; none when no migration was pending.
  virtual const std::optional<MigrationBackup>& migration_backup() const = 0;

 protected:
  ExperimentStore() = default;
};

}  // namespace ts::store
