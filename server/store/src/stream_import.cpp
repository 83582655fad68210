#include "stream_import.h"

#include <cstring>
#include <vector>

#include "series_blob.h"
#include "write_experiment.h"

namespace ts::store {
namespace {

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

Status Changed(const std::string& what) {
  return Status::IoError(what + ": the rows read the second time differ from those read the first time "
                                "(did the input change during the import?)");
}

// A time column of `rows` samples whose blob is written afterwards; its row id.
Result<std::int64_t> InsertTimebase(sqlite::Connection& db, std::int64_t experiment_id, const TableDigest& digest,
                                    const std::string& context) {
  auto stmt = PrepareTimebaseInsert(db, context);
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, experiment_id));
  TS_RETURN_IF_ERROR(stmt->BindInt(2, static_cast<std::int64_t>(digest.rows)));
  TS_RETURN_IF_ERROR(stmt->BindZeroBlob(3, sizeof(double) * digest.rows));
  TS_RETURN_IF_ERROR(stmt->BindInt(4, digest.times_crc));
  TS_RETURN_IF_ERROR(stmt->Run());
  return db.LastInsertRowId();
}

// Inserts a row per series i < `count` with `stmt` (PrepareSensorInsert's or PrepareSignalInsert's):
// bind_name(s, i) binds the parameters that name series i, those from `series_column` on its sample
// count, time column `timebase`, a blob of zeros for WriteRows to fill and its checksum. The rows'
// ids, in order. An insert that fails says which series, as label(i) ("sensor 'T1'").
template <typename BindName, typename Label>
Result<std::vector<std::int64_t>> InsertSeriesRows(sqlite::Connection& db, Result<sqlite::Statement> stmt,
                                                   std::size_t count, int series_column, const TableDigest& digest,
                                                   std::int64_t timebase, BindName bind_name, Label label) {
  if (!stmt.ok()) return stmt.status();
  sqlite::Statement& s = *stmt;
  std::vector<std::int64_t> ids;
  ids.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    TS_RETURN_IF_ERROR(bind_name(s, i));
    TS_RETURN_IF_ERROR(s.BindInt(series_column, static_cast<std::int64_t>(digest.rows)));
    TS_RETURN_IF_ERROR(s.BindInt(series_column + 1, timebase));
    TS_RETURN_IF_ERROR(s.BindZeroBlob(series_column + 2, sizeof(float) * digest.rows));
    TS_RETURN_IF_ERROR(s.BindInt(series_column + 3, digest.series_crc[i]));
    Status st = s.Run();
    if (!st.ok()) return Status(st.code(), st.message() + " (" + label(i) + ")");
    ids.push_back(db.LastInsertRowId());
  }
  return ids;
}

Result<std::vector<std::int64_t>> InsertSensorRows(sqlite::Connection& db, std::int64_t experiment_id,
                                                   const std::vector<core::Sensor>& sensors, const TableDigest& digest,
                                                   std::int64_t timebase, const std::string& context) {
  return InsertSeriesRows(
      db, PrepareSensorInsert(db, context), sensors.size(), /*series_column=*/9, digest, timebase,
      [&](sqlite::Statement& s, std::size_t i) { return BindSensorColumns(s, experiment_id, sensors[i]); },
      [&](std::size_t i) { return "sensor " + Quoted(sensors[i].id); });
}

Result<std::vector<std::int64_t>> InsertSignalRows(sqlite::Connection& db, std::int64_t experiment_id,
                                                   const std::vector<std::string>& names, const TableDigest& digest,
                                                   std::int64_t timebase, const std::string& context) {
  return InsertSeriesRows(
      db, PrepareSignalInsert(db, context), names.size(), /*series_column=*/3, digest, timebase,
      [&](sqlite::Statement& s, std::size_t i) {
        TS_RETURN_IF_ERROR(s.BindInt(1, experiment_id));
        return s.BindText(2, names[i]);
      },
      [&](std::size_t i) { return "signal " + Quoted(names[i]); });
}

// Reads `rows` (of `series` series) through again, handing each batch to visit(batch, bytes, done),
// `done` the rows before it, while visit returns true. Whether the rows were those `digest` counted
// as far as they went: false when there were more, fewer, or visit stopped the reading.
template <typename Visit>
Result<bool> ReadAgain(RowSource& rows, std::size_t series, const TableDigest& digest, Visit visit) {
  RowBatch batch = MakeBatch(series, digest.rows);
  BatchBytes bytes(batch.capacity);
  std::size_t done = 0;
  TS_RETURN_IF_ERROR(rows.Rewind());
  for (;;) {
    Result<std::size_t> n = NextBatch(rows, batch);
    if (!n.ok()) return n.status();
    if (*n == 0) break;
    if (done + *n > digest.rows) return false;
    Result<bool> more = visit(batch, bytes, done);
    if (!more.ok()) return more.status();
    if (!*more) return false;
    done += *n;
  }
  return done == digest.rows;
}

// Reads `rows` through again and writes each batch into the blobs inserted for it: the times into
// time column `timebase` (unless it is shared, and so written already), series s into row
// series_rows[s] of `table`. The rows must be those `digest` was taken of.
Status WriteRows(sqlite::Connection& db, RowSource& rows, const TableDigest& digest, std::optional<std::int64_t> timebase,
                 const char* table, const std::vector<std::int64_t>& series_rows, const std::string& what) {
  const std::size_t series = series_rows.size();
  std::optional<sqlite::Blob> times_blob, values_blob;
  std::uint32_t times_crc = 0;
  std::vector<std::uint32_t> series_crc(series, 0);
  auto write = [&](const RowBatch& batch, BatchBytes& bytes, std::size_t done) -> Result<bool> {
    const std::span<const std::byte> times = bytes.Times(batch);
    times_crc = Crc32(times, times_crc);
    if (timebase) {
      if (!times_blob) {
        auto opened = sqlite::Blob::Open(db, "timebases", "times", *timebase, /*writable=*/true, what + " (times)");
        if (!opened.ok()) return opened.status();
        times_blob.emplace(std::move(opened).value());
      }
      TS_RETURN_IF_ERROR(times_blob->Write(times, sizeof(double) * done));
    }
    for (std::size_t s = 0; s < series; ++s) {
      const std::span<const std::byte> values = bytes.Series(batch, s);
      series_crc[s] = Crc32(values, series_crc[s]);
      if (!values_blob) {
        auto opened = sqlite::Blob::Open(db, table, "values", series_rows[s], /*writable=*/true, what);
        if (!opened.ok()) return opened.status();
        values_blob.emplace(std::move(opened).value());
      } else {
        TS_RETURN_IF_ERROR(values_blob->MoveTo(series_rows[s]));
      }
      TS_RETURN_IF_ERROR(values_blob->Write(values, sizeof(float) * done));
    }
    return true;
  };
  auto complete = ReadAgain(rows, series, digest, write);
  if (!complete.ok()) return complete.status();
  // The checksums stored are the first reading's: they must be those of what was written.
  if (!*complete || times_crc != digest.times_crc || series_crc != digest.series_crc) return Changed(what);
  return Status::Ok();
}

// Whether `rows` has the times of stored time column `timebase` (of `digest.rows` samples), bit
// for bit. Reads `rows` through once more; rows other than those checked are not (WriteRows says so).
Result<bool> SameTimes(sqlite::Connection& db, RowSource& rows, std::size_t series, const TableDigest& digest,
                       std::int64_t timebase, const std::string& what) {
  auto blob = sqlite::Blob::Open(db, "timebases", "times", timebase, /*writable=*/false, what);
  if (!blob.ok()) return blob.status();
  std::vector<std::byte> stored;
  auto compare = [&](const RowBatch& batch, BatchBytes& bytes, std::size_t done) -> Result<bool> {
    const std::span<const std::byte> times = bytes.Times(batch);
    stored.resize(times.size());
    TS_RETURN_IF_ERROR(blob->Read(std::span<std::byte>(stored.data(), times.size()), sizeof(double) * done));
    return std::memcmp(stored.data(), times.data(), times.size()) == 0;
  };
  return ReadAgain(rows, series, digest, compare);
}

}  // namespace

Result<CheckedSource> CheckSource(ExperimentSource& source) {
  CheckedSource checked;
  auto readings = DigestRows(source.readings(), source.sensors().size());
  if (!readings.ok()) return readings.status();
  checked.readings = std::move(readings).value();
  auto signals = source.Signals();
  if (!signals.ok()) return signals.status();
  checked.signals = std::move(signals).value();
  if (checked.signals.table != nullptr) {
    auto digest = DigestRows(*checked.signals.table, checked.signals.names.size());
    if (!digest.ok()) return digest.status();
    checked.signals_digest = std::move(digest).value();
  }
  return checked;
}

Result<ImportedExperiment> InsertStreamed(sqlite::Connection& db, ExperimentSource& source,
                                          const CheckedSource& checked, std::int64_t imported_at_unix_s,
                                          const std::string& context) {
  const core::ExperimentInfo& info = source.info();
  const std::vector<core::Sensor>& sensors = source.sensors();
  const TableDigest& readings = checked.readings;
  const bool any_sample = !sensors.empty() && readings.rows > 0;
  ImportedExperiment out;
  out.name = info.name;
  out.sensor_count = sensors.size();
  out.sample_count = sensors.size() * readings.rows;
  out.start_time_s = any_sample ? readings.first_time_s : 0;
  out.end_time_s = any_sample ? readings.last_time_s : 0;

  auto id = InsertExperimentHeader(db, info, {out.start_time_s, out.end_time_s}, imported_at_unix_s, context);
  if (!id.ok()) return id.status();

  // As InsertExperiment: a time column is written when the first series that uses it is.
  std::optional<std::int64_t> readings_timebase;
  if (!sensors.empty()) {
    auto timebase = InsertTimebase(db, *id, readings, context);
    if (!timebase.ok()) return timebase.status();
    readings_timebase = *timebase;
    auto rows = InsertSensorRows(db, *id, sensors, readings, *timebase, context);
    if (!rows.ok()) return rows.status();
    TS_RETURN_IF_ERROR(
        WriteRows(db, source.readings(), readings, *timebase, "sensors", *rows, context + ": writing the readings"));
  }

  const SignalTable& signals = checked.signals;
  if (signals.table == nullptr || signals.names.empty()) return out;
  const TableDigest& digest = *checked.signals_digest;
  const std::string what = context + ": writing the signals";
  bool shared = readings_timebase && digest.rows == readings.rows && digest.times_crc == readings.times_crc;
  if (shared) {
    auto same = SameTimes(db, *signals.table, signals.names.size(), digest, *readings_timebase, what);
    if (!same.ok()) return same.status();
    shared = *same;
  }
  std::int64_t timebase = 0;
  if (shared) {
    timebase = *readings_timebase;
  } else {
    auto inserted = InsertTimebase(db, *id, digest, context);
    if (!inserted.ok()) return inserted.status();
    timebase = *inserted;
  }
  auto rows = InsertSignalRows(db, *id, signals.names, digest, timebase, context);
  if (!rows.ok()) return rows.status();
  TS_RETURN_IF_ERROR(WriteRows(db, *signals.table, digest, shared ? std::nullopt : std::optional<std::int64_t>(timebase),
                               "signals", *rows, what));
  return out;
}

}  // namespace ts::store
