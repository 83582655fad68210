// Writing one experiment into the schema of db/migrations: the experiment row, its ranges and
// derivation constants, one shared time column per distinct set of sample times, and one row per
// sensor and signal. Internal to ts_store; REQUIRES: no other thread uses `db` during the call.
#pragma once

#include <cstdint>

#include "sqlite.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::store {

// What the store refuses before touching the database: a series whose times and values differ in
// length (kInvalidArgument naming the experiment and the series).
Status CheckImportable(const core::Experiment& experiment);

// Inserts `experiment`. kAlreadyExists when its name is taken; a schema rule it breaks (a duplicated
// sensor id, a NaN position, an unknown scale ...) is kInvalidArgument naming what was being written.
// REQUIRES: a write transaction is open on `db`; the caller rolls it back on any error.
Status InsertExperiment(sqlite::Connection& db, const core::Experiment& experiment, std::int64_t imported_at_unix_s);

}  // namespace ts::store
