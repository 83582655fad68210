// Writing one experiment into the schema of db/migrations: the experiment row, its ranges and
// derivation constants, one shared time column per distinct set of sample times, and one row per
// sensor and signal. Internal to ts_store; REQUIRES: no other thread uses `db` during the call.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "sqlite.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::store {

// What the store refuses before touching the database: a series whose times and values differ in
// length (kInvalidArgument naming the experiment and the series).
Status CheckImportable(const core::Experiment& experiment);

// Whether an experiment named `name` is stored. `context` names the import, for errors.
Result<bool> NameTaken(sqlite::Connection& db, const std::string& name, const std::string& context);

// The statement inserting one time column: experiment id, sample count, times blob, its CRC-32.
Result<sqlite::Statement> PrepareTimebaseInsert(sqlite::Connection& db, const std::string& context);
// The statements inserting one sensor row and one signal row. Their first parameters name the
// series (1-8 of a sensor's, bound by BindSensorColumns; 1-2 of a signal's: experiment id, name),
// the last four are its sample count, time column id, values blob and the blob's CRC-32.
Result<sqlite::Statement> PrepareSensorInsert(sqlite::Connection& db, const std::string& context);
Result<sqlite::Statement> PrepareSignalInsert(sqlite::Connection& db, const std::string& context);

// Binds parameters 1-8 of PrepareSensorInsert's statement: the experiment id and `sensor`'s id,
// kind, quantity, unit and position.
Status BindSensorColumns(sqlite::Statement& s, std::int64_t experiment_id, const core::Sensor& sensor);

// Inserts the experiment row of `info` (with `span`, the first and last sample time of any sensor)
// and its ranges and derivation constants; the new experiment's id. Errors as InsertExperiment's.
// REQUIRES: a write transaction is open on `db`.
Result<std::int64_t> InsertExperimentHeader(sqlite::Connection& db, const core::ExperimentInfo& info,
                                            core::Range span, std::int64_t imported_at_unix_s,
                                            const std::string& context);

// Inserts `experiment`. kAlreadyExists when its name is taken; a schema rule it breaks (a duplicated
// sensor id, a NaN position, an unknown scale ...) is kInvalidArgument naming what was being written.
// REQUIRES: a write transaction is open on `db`; the caller rolls it back on any error.
Status InsertExperiment(sqlite::Connection& db, const core::Experiment& experiment, std::int64_t imported_at_unix_s);

}  // namespace ts::store
