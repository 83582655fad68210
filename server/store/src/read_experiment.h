// Reading experiments back from the schema of db/migrations. Internal to ts_store;
// REQUIRES: no other thread uses `db` during a call, and a read (or write) transaction is open so the
// several SELECTs see one snapshot.
#pragma once

#include <string_view>
#include <vector>

#include "sqlite.h"
#include "ts/core/experiment.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::store {

// Every experiment's summary, ordered by name (byte order).
Result<std::vector<ExperimentSummary>> ReadSummaries(sqlite::Connection& db);

// The whole experiment: sensors and signals in the order they were imported, series decoded.
// kNotFound "no experiment named 'x'"; a series whose stored blobs do not match its sample count,
// or an unknown kind or quantity, is kIoError naming the experiment and the sensor or signal.
Result<core::Experiment> ReadExperiment(sqlite::Connection& db, std::string_view name);

}  // namespace ts::store
