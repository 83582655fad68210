#include "read_experiment.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "live_rows.h"
#include "series_blob.h"

namespace ts::store {
namespace {

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

struct Timebase {
  std::int64_t sample_count = 0;
  std::vector<double> times_s;
  std::string damage;  // empty when the blob held sample_count float64s matching its checksum
};

// Whether the blob in `column` matches the CRC-32 in `crc_column` (NULL: stored unchecked, accepted).
bool ChecksumMatches(const sqlite::Statement& stmt, int column, int crc_column) {
  if (stmt.IsNull(crc_column)) return true;
  return static_cast<std::int64_t>(Crc32(stmt.Blob(column))) == stmt.Int(crc_column);
}

Result<std::map<std::int64_t, Timebase>> ReadTimebases(sqlite::Connection& db, std::int64_t experiment_id,
                                                       const std::string& context) {
  auto stmt = db.Prepare("SELECT id, sample_count, times, times_crc32 FROM timebases WHERE experiment_id = ?1",
                         context + ": reading time columns");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, experiment_id));
  std::map<std::int64_t, Timebase> out;
  TS_RETURN_IF_ERROR(stmt->ForEachRow([&] {
    Timebase tb;
    tb.sample_count = stmt->Int(1);
    std::optional<std::vector<double>> times;
    if (tb.sample_count >= 0 && stmt->Type(2) == SQLITE_BLOB)
      times = DecodeTimes(stmt->Blob(2), static_cast<std::size_t>(tb.sample_count));
    if (!times) {
      tb.damage = "its stored times are corrupt (not " + std::to_string(tb.sample_count) +
                  " little-endian float64 samples)";
    } else if (!ChecksumMatches(*stmt, 2, 3)) {
      tb.damage = "its stored times are damaged (their CRC-32 does not match the one stored when they were written)";
    } else {
      tb.times_s = std::move(*times);
    }
    // A broken time column is reported by the first series that uses it, which names a sensor.
    out.emplace(stmt->Int(0), std::move(tb));
    return Status::Ok();
  }));
  return out;
}

// The series of the row `stmt` stands on: sample_count in column `count_col`, timebase_id in
// `count_col + 1`, the values blob in `count_col + 2`, its CRC-32 in `count_col + 3`.
Result<core::Series> DecodeSeries(const sqlite::Statement& stmt, int count_col,
                                  const std::map<std::int64_t, Timebase>& timebases, const std::string& what) {
  const std::int64_t count = stmt.Int(count_col);
  auto tb = timebases.find(stmt.Int(count_col + 1));
  if (tb == timebases.end()) return Status::IoError(what + ": its time column is missing from the database");
  if (!tb->second.damage.empty()) return Status::IoError(what + ": " + tb->second.damage);
  if (count != tb->second.sample_count)
    return Status::IoError(what + ": " + std::to_string(count) + " stored values but " +
                           std::to_string(tb->second.sample_count) + " stored times");
  std::optional<std::vector<float>> values;
  if (stmt.Type(count_col + 2) == SQLITE_BLOB)
    values = DecodeValues(stmt.Blob(count_col + 2), static_cast<std::size_t>(count));
  if (!values)
    return Status::IoError(what + ": its stored values are corrupt (" +
                           std::to_string(stmt.Blob(count_col + 2).size()) + " bytes, expected " +
                           std::to_string(count) + " little-endian float32 samples)");
  if (!ChecksumMatches(stmt, count_col + 2, count_col + 3))
    return Status::IoError(what + ": its stored values are damaged (their CRC-32 does not match the one stored "
                           "when they were written); re-import the experiment");
  return core::Series{tb->second.times_s, std::move(*values)};
}

Status ReadInfo(sqlite::Connection& db, std::string_view name, core::ExperimentInfo& info, std::int64_t& id) {
  auto stmt = db.Prepare(
      "SELECT id, name, title, description, source, scale, scale_factor, tunnel_length_m, tunnel_width_m, "
      "tunnel_height_m, tunnel_cross_section, fire_x_m, fire_y_m, fire_z_m, fire_size_x_m, fire_size_y_m, "
      "fire_size_z_m, fire_peak_hrr_kw, ventilation_kind, ventilation_velocity_m_s, ventilation_direction, "
      "fire_temperature_c, visibility_factor, max_visibility_m, fire_ignition_s FROM experiments WHERE name = ?1",
      "loading experiment " + Quoted(name));
  if (!stmt.ok()) return stmt.status();
  sqlite::Statement& s = *stmt;
  TS_RETURN_IF_ERROR(s.BindText(1, name));
  auto row = s.Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no experiment named " + Quoted(name));
  id = s.Int(0);
  info.name = s.Text(1);
  info.title = s.Text(2);
  info.description = s.Text(3);
  info.source = s.Text(4);
  info.scale = s.Text(5);
  info.scale_factor = s.Double(6);
  info.tunnel = core::Tunnel{s.Double(7), s.Double(8), s.Double(9), s.Text(10)};
  info.fire.base_centre = {s.Double(11), s.Double(12), s.Double(13)};
  info.fire.size_m = {s.Double(14), s.Double(15), s.Double(16)};
  info.fire.peak_hrr_kw = s.IsNull(17) ? std::nullopt : std::optional<double>(s.Double(17));
  info.ventilation.kind = s.Text(18);
  info.ventilation.velocity_m_s = s.IsNull(19) ? std::nullopt : std::optional<double>(s.Double(19));
  info.ventilation.direction = s.Text(20);
  info.thresholds = core::Thresholds{s.Double(21), s.Double(22), s.Double(23)};
  info.fire.ignition_s = s.IsNull(24) ? std::nullopt : std::optional<double>(s.Double(24));
  return Status::Ok();
}

Status ReadRangesAndDerivation(sqlite::Connection& db, std::int64_t id, core::ExperimentInfo& info,
                               const std::string& context) {
  auto ranges = db.Prepare("SELECT key, min, max FROM ranges WHERE experiment_id = ?1", context + ": reading ranges");
  if (!ranges.ok()) return ranges.status();
  TS_RETURN_IF_ERROR(ranges->BindInt(1, id));
  TS_RETURN_IF_ERROR(ranges->ForEachRow([&] {
    info.ranges[ranges->Text(0)] = core::Range{ranges->Double(1), ranges->Double(2)};
    return Status::Ok();
  }));
  auto derivation =
      db.Prepare("SELECT key, value FROM derivation WHERE experiment_id = ?1", context + ": reading derivation");
  if (!derivation.ok()) return derivation.status();
  TS_RETURN_IF_ERROR(derivation->BindInt(1, id));
  return derivation->ForEachRow([&] {
    info.derivation[derivation->Text(0)] = derivation->Double(1);
    return Status::Ok();
  });
}

Status ReadSensors(sqlite::Connection& db, std::int64_t id, const std::map<std::int64_t, Timebase>& timebases,
                   std::vector<core::Sensor>& sensors, const std::string& context) {
  auto stmt = db.Prepare(
      "SELECT sensor_id, kind, quantity, x_m, y_m, z_m, sample_count, timebase_id, \"values\", values_crc32 "
      "FROM sensors "
      "WHERE experiment_id = ?1 ORDER BY id",
      context + ": reading sensors");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  return stmt->ForEachRow([&] {
    core::Sensor sensor;
    sensor.id = stmt->Text(0);
    const std::string what = context + " sensor " + Quoted(sensor.id);
    const std::string kind = stmt->Text(1);
    const std::string quantity = stmt->Text(2);
    auto parsed_kind = core::ParseKind(kind);
    if (!parsed_kind) return Status::IoError(what + ": unknown kind " + Quoted(kind) + " in the database");
    auto parsed_quantity = core::ParseQuantity(quantity);
    if (!parsed_quantity) return Status::IoError(what + ": unknown quantity " + Quoted(quantity) + " in the database");
    sensor.kind = *parsed_kind;
    sensor.quantity = *parsed_quantity;
    sensor.position = {stmt->Double(3), stmt->Double(4), stmt->Double(5)};
    auto series = DecodeSeries(*stmt, 6, timebases, what);
    if (!series.ok()) return series.status();
    sensor.series = std::move(*series);
    sensors.push_back(std::move(sensor));
    return Status::Ok();
  });
}

Status ReadSignals(sqlite::Connection& db, std::int64_t id, const std::map<std::int64_t, Timebase>& timebases,
                   std::vector<core::Signal>& signals, const std::string& context) {
  auto stmt =
      db.Prepare("SELECT name, sample_count, timebase_id, \"values\", values_crc32 FROM signals "
                 "WHERE experiment_id = ?1 ORDER BY id",
                 context + ": reading signals");
  if (!stmt.ok()) return stmt.status();
  TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
  return stmt->ForEachRow([&] {
    core::Signal signal;
    signal.name = stmt->Text(0);
    auto series = DecodeSeries(*stmt, 1, timebases, context + " signal " + Quoted(signal.name));
    if (!series.ok()) return series.status();
    signal.series = std::move(*series);
    signals.push_back(std::move(signal));
    return Status::Ok();
  });
}

}  // namespace

Result<std::vector<ExperimentSummary>> ReadSummaries(sqlite::Connection& db) {
  auto stmt = db.Prepare(
      "SELECT e.name, e.title, e.scale, (SELECT COUNT(*) FROM sensors s WHERE s.experiment_id = e.id), "
      "e.start_time_s, e.end_time_s, e.imported_at, COALESCE(e.fire_ignition_s, e.start_time_s), e.live "
      "FROM experiments e "
      "ORDER BY e.name",
      "listing experiments");
  if (!stmt.ok()) return stmt.status();
  std::vector<ExperimentSummary> out;
  TS_RETURN_IF_ERROR(stmt->ForEachRow([&] {
    ExperimentSummary s;
    s.name = stmt->Text(0);
    s.title = stmt->Text(1);
    s.scale = stmt->Text(2);
    s.sensor_count = static_cast<int>(stmt->Int(3));
    s.start_time_s = stmt->Double(4);
    s.end_time_s = stmt->Double(5);
    s.imported_at_unix_s = stmt->Int(6);
    s.ignition_s = stmt->Double(7);
    s.live = stmt->Int(8) != 0;
    out.push_back(std::move(s));
    return Status::Ok();
  }));
  return out;
}

Result<core::Experiment> ReadExperiment(sqlite::Connection& db, std::string_view name) {
  core::Experiment experiment;
  std::int64_t id = 0;
  TS_RETURN_IF_ERROR(ReadInfo(db, name, experiment.info, id));
  const std::string context = "experiment " + Quoted(name);
  TS_RETURN_IF_ERROR(ReadRangesAndDerivation(db, id, experiment.info, context));
  auto timebases = ReadTimebases(db, id, context);
  if (!timebases.ok()) return timebases.status();
  TS_RETURN_IF_ERROR(ReadSensors(db, id, *timebases, experiment.sensors, context));
  TS_RETURN_IF_ERROR(ReadSignals(db, id, *timebases, experiment.signals, context));
  auto live = ReadLiveRecord(db, name);
  if (!live.ok()) return live.status();
  if (live->status.live) TS_RETURN_IF_ERROR(FillFromLiveRows(db, id, experiment, context));
  return experiment;
}

}  // namespace ts::store
