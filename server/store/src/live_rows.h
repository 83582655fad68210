// The rows of live experiments in the schema of db/migrations (004_live_rows.sql): one table row per
// reading or signal row, holding every column of its table as float32 (docs/store.md, "Live
// experiments"). Appending inserts and never rewrites; loading merges the rows into the series an
// import of the same rows would give. Internal to ts_store; REQUIRES: no other thread uses `db`
// during a call, and a transaction is open (a write transaction for AppendRows and MarkLive).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "sqlite.h"
#include "ts/core/experiment.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::store {

// The experiment's id and live status; kNotFound "no experiment named 'x'".
struct LiveRecord {
  std::int64_t id = 0;
  LiveStatus status;
};
Result<LiveRecord> ReadLiveRecord(sqlite::Connection& db, std::string_view name);

// Marks the experiment `id` live with `late_window_s`, or ordinary (live = false).
Status MarkLive(sqlite::Connection& db, std::int64_t id, bool live, double late_window_s, const std::string& context);

// Inserts `rows` into the table of live experiment `record` (duplicates dropped, conflicts and late
// rows refused, as ExperimentStore::AppendLive says) and moves the experiment's end time.
Result<LiveAppended> AppendRows(sqlite::Connection& db, std::string_view name, const LiveRecord& record,
                                const LiveRows& rows);

// Fills the series of `experiment` (its sensors and signals in stored order, series empty) from the
// stored rows of experiment `id`: every sensor gets the readings' times, every signal the signals'.
// kIoError naming the row when a stored row is damaged.
Status FillFromLiveRows(sqlite::Connection& db, std::int64_t id, core::Experiment& experiment,
                        const std::string& context);

// Deletes the stored rows of experiment `id`.
Status DeleteLiveRows(sqlite::Connection& db, std::int64_t id, const std::string& context);

}  // namespace ts::store
