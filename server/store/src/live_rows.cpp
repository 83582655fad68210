#include "live_rows.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <vector>

#include "series_blob.h"

namespace ts::store {
namespace {

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string Number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

int Kind(LiveTable table) { return static_cast<int>(table); }

// Bit-for-bit equality, so NaN (a missing sample) equals NaN and -0 differs from 0 as stored.
bool SameBits(std::span<const std::byte> stored, std::span<const float> row) {
  std::vector<std::byte> encoded(row.size() * 4);
  EncodeValuesInto(row, encoded);
  return stored.size() == encoded.size() && std::memcmp(stored.data(), encoded.data(), encoded.size()) == 0;
}

// The first column where `stored` and `row` differ, for the refusal's message.
std::size_t FirstDifference(std::span<const std::byte> stored, std::span<const float> row) {
  auto decoded = DecodeValues(stored, row.size());
  if (!decoded) return 0;
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (std::memcmp(&(*decoded)[c], &row[c], sizeof(float)) != 0) return c;
  }
  return 0;
}

Result<std::int64_t> ColumnCount(sqlite::Connection& db, std::int64_t id, LiveTable table, const std::string& context) {
  auto stmt = db.Prepare(table == LiveTable::kReadings ? "SELECT COUNT(*) FROM sensors WHERE experiment_id = ?1"
                                                       : "SELECT COUNT(*) FROM signals WHERE experiment_id = ?1",
                         context + ": counting columns");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  return stmt->Int(0);
}

Result<LiveStatus::Table> ReadTable(sqlite::Connection& db, std::int64_t id, LiveTable table,
                                    const std::string& context) {
  auto stmt = db.Prepare(
      "SELECT COUNT(*), COALESCE(MAX(time_s), 0) FROM live_rows WHERE experiment_id = ?1 AND table_kind = ?2",
      context + ": reading its rows' extent");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  TS_RETURN_IF_ERROR(stmt->BindInt(2, Kind(table)));
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  return LiveStatus::Table{stmt->Int(0), stmt->Double(1)};
}

// Whether the batch is well formed: its width, finite times, each distinct, values finite or NaN.
Status CheckBatch(const LiveRows& rows, std::size_t columns) {
  const std::size_t n = rows.times_s.size();
  auto line = [&](std::size_t r) { return rows.source + ":" + std::to_string(rows.first_line + std::int64_t(r)); };
  if (rows.values.size() != n * columns)
    return Status::InvalidArgument(rows.source + ": " + std::to_string(rows.values.size()) + " values for " +
                                   std::to_string(n) + " rows of " + std::to_string(columns) + " columns");
  for (std::size_t r = 0; r < n; ++r) {
    if (!std::isfinite(rows.times_s[r])) return Status::InvalidArgument(line(r) + ": column time_s: not a finite time");
    for (std::size_t c = 0; c < columns; ++c) {
      const float v = rows.values[r * columns + c];
      if (std::isinf(v)) {
        const std::string name = c < rows.column_names.size() ? rows.column_names[c] : std::to_string(c);
        return Status::InvalidArgument(line(r) + ": column " + name + ": not a finite number");
      }
    }
  }
  return Status::Ok();
}

}  // namespace

Result<LiveRecord> ReadLiveRecord(sqlite::Connection& db, std::string_view name) {
  const std::string context = "experiment " + Quoted(name);
  auto stmt = db.Prepare("SELECT id, live, COALESCE(live_late_window_s, 0) FROM experiments WHERE name = ?1",
                         context + ": reading its live state");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindText(1, name));
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no experiment named " + Quoted(name));
  LiveRecord record;
  record.id = stmt->Int(0);
  record.status.live = stmt->Int(1) != 0;
  if (!record.status.live) return record;
  record.status.late_window_s = stmt->Double(2);
  auto readings = ReadTable(db, record.id, LiveTable::kReadings, context);
  if (!readings.ok()) return readings.status();
  auto signals = ReadTable(db, record.id, LiveTable::kSignals, context);
  if (!signals.ok()) return signals.status();
  record.status.readings = *readings;
  record.status.signals = *signals;
  return record;
}

Status MarkLive(sqlite::Connection& db, std::int64_t id, bool live, double late_window_s, const std::string& context) {
  auto stmt = db.Prepare("UPDATE experiments SET live = ?2, live_late_window_s = ?3 WHERE id = ?1",
                         context + ": marking it " + (live ? "live" : "closed"));
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  TS_RETURN_IF_ERROR(stmt->BindInt(2, live ? 1 : 0));
  TS_RETURN_IF_ERROR(stmt->BindOptional(3, live ? std::optional<double>(late_window_s) : std::nullopt));
  return stmt->Run();
}

Result<LiveAppended> AppendRows(sqlite::Connection& db, std::string_view name, const LiveRecord& record,
                                const LiveRows& rows) {
  const std::string context = "appending to experiment " + Quoted(name);
  if (!record.status.live)
    return Status::InvalidArgument("experiment " + Quoted(name) + " is not live: it was imported or closed");
  auto columns = ColumnCount(db, record.id, rows.table, context);
  if (!columns.ok()) return columns.status();
  const auto width = static_cast<std::size_t>(*columns);
  TS_RETURN_IF_ERROR(CheckBatch(rows, width));
  const LiveStatus::Table before = rows.table == LiveTable::kReadings ? record.status.readings : record.status.signals;

  const std::size_t n = rows.times_s.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return rows.times_s[a] < rows.times_s[b]; });
  auto line = [&](std::size_t r) { return rows.source + ":" + std::to_string(rows.first_line + std::int64_t(r)); };
  auto row_of = [&](std::size_t r) { return std::span<const float>(rows.values).subspan(r * width, width); };
  auto column = [&](std::size_t c) { return c < rows.column_names.size() ? rows.column_names[c] : std::to_string(c); };
  for (std::size_t i = 1; i < n; ++i) {
    if (rows.times_s[order[i]] == rows.times_s[order[i - 1]])
      return Status::InvalidArgument(line(std::max(order[i], order[i - 1])) + ": column time_s: " +
                                     Number(rows.times_s[order[i]]) + " s appears twice in the batch");
  }
  // Late means behind what was stored before this batch: a batch may span any time (a feeder
  // catching up after an outage sends minutes of rows at once).
  const double newest = before.rows > 0 ? before.until_s : -INFINITY;

  auto find =
      db.Prepare("SELECT \"values\" FROM live_rows WHERE experiment_id = ?1 AND table_kind = ?2 AND time_s = ?3",
                 context + ": looking for a stored row");
  if (!find.ok()) return find.status();
  auto insert = db.Prepare(
      "INSERT INTO live_rows (experiment_id, table_kind, time_s, column_count, \"values\", values_crc32) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
      context + ": storing a row");
  if (!insert.ok()) return insert.status();

  LiveAppended out;
  std::vector<std::byte> blob(width * 4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = order[i];
    const double t = rows.times_s[r];
    find->Reset();
    TS_RETURN_IF_ERROR(find->BindInt(1, record.id));
    TS_RETURN_IF_ERROR(find->BindInt(2, Kind(rows.table)));
    TS_RETURN_IF_ERROR(find->BindDouble(3, t));
    auto stored = find->Step();
    if (!stored.ok()) return stored.status();
    if (*stored) {
      if (SameBits(find->Blob(0), row_of(r))) {
        ++out.duplicates;
        continue;
      }
      const std::size_t c = FirstDifference(find->Blob(0), row_of(r));
      auto old = DecodeValues(find->Blob(0), width);
      return Status::InvalidArgument(line(r) + ": column " + column(c) + ": a row at t = " + Number(t) +
                                     " s is stored already with " + (old ? Number((*old)[c]) : "another value") +
                                     " there, not " + Number(row_of(r)[c]) + "; no row of the batch was stored");
    }
    if (t < newest - record.status.late_window_s)
      return Status::InvalidArgument(line(r) + ": column time_s: " + Number(t) + " s is more than the late window (" +
                                     Number(record.status.late_window_s) + " s) behind the newest row (" +
                                     Number(newest) + " s); no row of the batch was stored");
    EncodeValuesInto(row_of(r), blob);
    insert->Reset();
    TS_RETURN_IF_ERROR(insert->BindInt(1, record.id));
    TS_RETURN_IF_ERROR(insert->BindInt(2, Kind(rows.table)));
    TS_RETURN_IF_ERROR(insert->BindDouble(3, t));
    TS_RETURN_IF_ERROR(insert->BindInt(4, static_cast<std::int64_t>(width)));
    TS_RETURN_IF_ERROR(insert->BindBlob(5, blob));
    TS_RETURN_IF_ERROR(insert->BindInt(6, static_cast<std::int64_t>(Crc32(blob))));
    TS_RETURN_IF_ERROR(insert->Run());
    if (out.appended == 0) out.earliest_appended_s = t;
    ++out.appended;
  }
  auto after = ReadTable(db, record.id, rows.table, context);
  if (!after.ok()) return after.status();
  out.table = *after;
  if (rows.table == LiveTable::kReadings && out.appended > 0) {
    auto span = db.Prepare(
        "UPDATE experiments SET start_time_s = (SELECT MIN(time_s) FROM live_rows WHERE experiment_id = ?1 AND "
        "table_kind = 0), end_time_s = (SELECT MAX(time_s) FROM live_rows WHERE experiment_id = ?1 AND table_kind = 0) "
        "WHERE id = ?1",
        context + ": moving its record span");
    if (!span.ok()) return span.status();
    TS_RETURN_IF_ERROR(span->BindInt(1, record.id));
    TS_RETURN_IF_ERROR(span->Run());
  }
  return out;
}

Status FillFromLiveRows(sqlite::Connection& db, std::int64_t id, core::Experiment& experiment,
                        const std::string& context) {
  for (LiveTable table : {LiveTable::kReadings, LiveTable::kSignals}) {
    const std::size_t width = table == LiveTable::kReadings ? experiment.sensors.size() : experiment.signals.size();
    auto extent = ReadTable(db, id, table, context);
    if (!extent.ok()) return extent.status();
    std::vector<core::Series*> series;
    if (table == LiveTable::kReadings) {
      for (core::Sensor& s : experiment.sensors) series.push_back(&s.series);
    } else {
      for (core::Signal& s : experiment.signals) series.push_back(&s.series);
    }
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(extent->rows));
    for (core::Series* s : series) s->values.reserve(static_cast<std::size_t>(extent->rows));
    auto stmt = db.Prepare(
        "SELECT time_s, column_count, \"values\", values_crc32 FROM live_rows WHERE experiment_id = ?1 AND "
        "table_kind = ?2 ORDER BY time_s",
        context + ": reading its live rows");
    if (!stmt.ok()) return stmt.status();
    TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
    TS_RETURN_IF_ERROR(stmt->BindInt(2, Kind(table)));
    TS_RETURN_IF_ERROR(stmt->ForEachRow([&]() -> Status {
      const double t = stmt->Double(0);
      const std::string what = context + ": its live " + (table == LiveTable::kReadings ? "reading" : "signal") +
                               " row at t = " + Number(t) + " s";
      if (stmt->Int(1) != static_cast<std::int64_t>(width))
        return Status::IoError(what + " has " + std::to_string(stmt->Int(1)) + " columns, not " +
                               std::to_string(width));
      auto values = DecodeValues(stmt->Blob(2), width);
      if (!values || static_cast<std::int64_t>(Crc32(stmt->Blob(2))) != stmt->Int(3))
        return Status::IoError(what + " is damaged (its CRC-32 does not match the one stored when it was written)");
      times.push_back(t);
      for (std::size_t c = 0; c < width; ++c) series[c]->values.push_back((*values)[c]);
      return Status::Ok();
    }));
    for (core::Series* s : series) s->times_s = times;
  }
  return Status::Ok();
}

Status DeleteLiveRows(sqlite::Connection& db, std::int64_t id, const std::string& context) {
  auto stmt = db.Prepare("DELETE FROM live_rows WHERE experiment_id = ?1", context + ": deleting its live rows");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  return stmt->Run();
}

}  // namespace ts::store
