// ExperimentStore::ImportFrom's two readings of an ExperimentSource (docs/store.md, "Imports in
// bounded memory"): CheckSource reads every table through once, before the write transaction,
// for its checksums; InsertStreamed then inserts the rows with blobs of the right length, zeros
// as yet, and reads the tables a second time, writing each batch into them (sqlite3_blob). What
// is held is one batch, never a whole table. The rows stored are those InsertExperiment stores
// for the same experiment. Internal to ts_store; REQUIRES: no other thread uses `db` meanwhile.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "row_digest.h"
#include "sqlite.h"
#include "ts/status.h"
#include "ts/store/experiment_source.h"
#include "ts/store/experiment_store.h"

namespace ts::store {

struct CheckedSource {
  TableDigest readings;
  SignalTable signals;                        // as the source handed it out
  std::optional<TableDigest> signals_digest;  // set when signals.table is
};

// The first reading: the readings, then the signals. The source's errors, unchanged.
Result<CheckedSource> CheckSource(ExperimentSource& source);

// The second reading, into the database: the experiment row, its ranges and derivation, a time
// column per distinct set of times (readings and signals share one when their times are equal),
// the sensors and the signals. kIoError when a table hands out other rows than the first time.
// REQUIRES: a write transaction is open on `db`, and no experiment of the source's name is stored;
// the caller rolls back on any error.
Result<ImportedExperiment> InsertStreamed(sqlite::Connection& db, ExperimentSource& source,
                                          const CheckedSource& checked, std::int64_t imported_at_unix_s,
                                          const std::string& context);

}  // namespace ts::store
