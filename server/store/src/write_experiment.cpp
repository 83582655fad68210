#include "write_experiment.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "series_blob.h"

namespace ts::store {
namespace {

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

Status CheckSeries(const core::Series& series, const std::string& what) {
  if (series.times_s.size() == series.values.size()) return Status::Ok();
  return Status::InvalidArgument(what + " has " + std::to_string(series.times_s.size()) + " times but " +
                                 std::to_string(series.values.size()) + " values");
}

// Writes each distinct time column once per experiment and hands out its row id.
class TimebaseWriter {
 public:
  TimebaseWriter(sqlite::Connection& db, sqlite::Statement insert, std::int64_t experiment_id)
      : db_(db), insert_(std::move(insert)), experiment_id_(experiment_id) {}

  Result<std::int64_t> IdFor(const std::vector<double>& times_s) {
    std::vector<std::byte> bytes = EncodeTimes(times_s);
    std::string key(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (auto it = ids_.find(key); it != ids_.end()) return it->second;
    TS_RETURN_IF_ERROR(insert_.BindInt(1, experiment_id_));
    TS_RETURN_IF_ERROR(insert_.BindInt(2, static_cast<std::int64_t>(times_s.size())));
    TS_RETURN_IF_ERROR(insert_.BindBlob(3, bytes));
    TS_RETURN_IF_ERROR(insert_.BindInt(4, Crc32(bytes)));
    TS_RETURN_IF_ERROR(insert_.Run());
    const std::int64_t id = db_.LastInsertRowId();
    ids_.emplace(std::move(key), id);
    return id;
  }

 private:
  sqlite::Connection& db_;
  sqlite::Statement insert_;
  std::int64_t experiment_id_;
  std::unordered_map<std::string, std::int64_t> ids_;  // encoded times -> timebases.id
};

Result<std::int64_t> InsertExperimentRow(sqlite::Connection& db, const core::ExperimentInfo& info,
                                         core::Range span, std::int64_t imported_at,
                                         const std::string& context) {
  auto stmt = db.Prepare(
      "INSERT INTO experiments (name, title, description, source, scale, scale_factor, tunnel_length_m, "
      "tunnel_width_m, tunnel_height_m, tunnel_cross_section, fire_x_m, fire_y_m, fire_z_m, fire_size_x_m, "
      "fire_size_y_m, fire_size_z_m, fire_peak_hrr_kw, ventilation_kind, ventilation_velocity_m_s, "
      "ventilation_direction, fire_temperature_c, visibility_factor, max_visibility_m, imported_at, start_time_s, "
      "end_time_s, fire_ignition_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, "
      "?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27)",
      context + ": inserting the experiment row");
  if (!stmt.ok()) return stmt.status();
  sqlite::Statement& s = *stmt;
  TS_RETURN_IF_ERROR(s.BindText(1, info.name));
  TS_RETURN_IF_ERROR(s.BindText(2, info.title));
  TS_RETURN_IF_ERROR(s.BindText(3, info.description));
  TS_RETURN_IF_ERROR(s.BindText(4, info.source));
  TS_RETURN_IF_ERROR(s.BindText(5, info.scale));
  TS_RETURN_IF_ERROR(s.BindDouble(6, info.scale_factor));
  TS_RETURN_IF_ERROR(s.BindDouble(7, info.tunnel.length_m));
  TS_RETURN_IF_ERROR(s.BindDouble(8, info.tunnel.width_m));
  TS_RETURN_IF_ERROR(s.BindDouble(9, info.tunnel.height_m));
  TS_RETURN_IF_ERROR(s.BindText(10, info.tunnel.cross_section));
  TS_RETURN_IF_ERROR(s.BindDouble(11, info.fire.base_centre.x));
  TS_RETURN_IF_ERROR(s.BindDouble(12, info.fire.base_centre.y));
  TS_RETURN_IF_ERROR(s.BindDouble(13, info.fire.base_centre.z));
  TS_RETURN_IF_ERROR(s.BindDouble(14, info.fire.size_m.x));
  TS_RETURN_IF_ERROR(s.BindDouble(15, info.fire.size_m.y));
  TS_RETURN_IF_ERROR(s.BindDouble(16, info.fire.size_m.z));
  TS_RETURN_IF_ERROR(s.BindOptional(17, info.fire.peak_hrr_kw));
  TS_RETURN_IF_ERROR(s.BindText(18, info.ventilation.kind));
  TS_RETURN_IF_ERROR(s.BindOptional(19, info.ventilation.velocity_m_s));
  TS_RETURN_IF_ERROR(s.BindText(20, info.ventilation.direction));
  TS_RETURN_IF_ERROR(s.BindDouble(21, info.thresholds.fire_temperature_c));
  TS_RETURN_IF_ERROR(s.BindDouble(22, info.thresholds.visibility_factor));
  TS_RETURN_IF_ERROR(s.BindDouble(23, info.thresholds.max_visibility_m));
  TS_RETURN_IF_ERROR(s.BindInt(24, imported_at));
  TS_RETURN_IF_ERROR(s.BindDouble(25, span.min));
  TS_RETURN_IF_ERROR(s.BindDouble(26, span.max));
  TS_RETURN_IF_ERROR(s.BindOptional(27, info.fire.ignition_s));
  TS_RETURN_IF_ERROR(s.Run());
  return db.LastInsertRowId();
}

Status InsertRanges(sqlite::Connection& db, const core::ExperimentInfo& info, std::int64_t id,
                    const std::string& context) {
  auto stmt = db.Prepare("INSERT INTO ranges (experiment_id, key, min, max) VALUES (?1, ?2, ?3, ?4)",
                         context + ": inserting ranges");
  if (!stmt.ok()) return stmt.status();
  for (const auto& [key, range] : info.ranges) {
    TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
    TS_RETURN_IF_ERROR(stmt->BindText(2, key));
    TS_RETURN_IF_ERROR(stmt->BindDouble(3, range.min));
    TS_RETURN_IF_ERROR(stmt->BindDouble(4, range.max));
    Status st = stmt->Run();
    if (!st.ok()) return Status(st.code(), st.message() + " (range " + Quoted(key) + ")");
  }
  return Status::Ok();
}

Status InsertDerivation(sqlite::Connection& db, const core::ExperimentInfo& info, std::int64_t id,
                        const std::string& context) {
  auto stmt = db.Prepare("INSERT INTO derivation (experiment_id, key, value) VALUES (?1, ?2, ?3)",
                         context + ": inserting derivation constants");
  if (!stmt.ok()) return stmt.status();
  for (const auto& [key, value] : info.derivation) {
    TS_RETURN_IF_ERROR(stmt->BindInt(1, id));
    TS_RETURN_IF_ERROR(stmt->BindText(2, key));
    TS_RETURN_IF_ERROR(stmt->BindDouble(3, value));
    Status st = stmt->Run();
    if (!st.ok()) return Status(st.code(), st.message() + " (derivation " + Quoted(key) + ")");
  }
  return Status::Ok();
}

Status InsertSensors(sqlite::Connection& db, const std::vector<core::Sensor>& sensors, std::int64_t id,
                     TimebaseWriter& timebases, const std::string& context) {
  auto stmt = PrepareSensorInsert(db, context);
  if (!stmt.ok()) return stmt.status();
  for (const core::Sensor& sensor : sensors) {
    auto timebase = timebases.IdFor(sensor.series.times_s);
    Status st = timebase.status();
    if (st.ok()) {
      sqlite::Statement& s = *stmt;
      TS_RETURN_IF_ERROR(BindSensorColumns(s, id, sensor));
      TS_RETURN_IF_ERROR(s.BindInt(9, static_cast<std::int64_t>(sensor.series.values.size())));
      TS_RETURN_IF_ERROR(s.BindInt(10, *timebase));
      const std::vector<std::byte> values = EncodeValues(sensor.series.values);
      TS_RETURN_IF_ERROR(s.BindBlob(11, values));
      TS_RETURN_IF_ERROR(s.BindInt(12, Crc32(values)));
      st = s.Run();
    }
    if (!st.ok()) return Status(st.code(), st.message() + " (sensor " + Quoted(sensor.id) + ")");
  }
  return Status::Ok();
}

Status InsertSignals(sqlite::Connection& db, const std::vector<core::Signal>& signals, std::int64_t id,
                     TimebaseWriter& timebases, const std::string& context) {
  auto stmt = PrepareSignalInsert(db, context);
  if (!stmt.ok()) return stmt.status();
  for (const core::Signal& signal : signals) {
    auto timebase = timebases.IdFor(signal.series.times_s);
    Status st = timebase.status();
    if (st.ok()) {
      sqlite::Statement& s = *stmt;
      TS_RETURN_IF_ERROR(s.BindInt(1, id));
      TS_RETURN_IF_ERROR(s.BindText(2, signal.name));
      TS_RETURN_IF_ERROR(s.BindInt(3, static_cast<std::int64_t>(signal.series.values.size())));
      TS_RETURN_IF_ERROR(s.BindInt(4, *timebase));
      const std::vector<std::byte> values = EncodeValues(signal.series.values);
      TS_RETURN_IF_ERROR(s.BindBlob(5, values));
      TS_RETURN_IF_ERROR(s.BindInt(6, Crc32(values)));
      st = s.Run();
    }
    if (!st.ok()) return Status(st.code(), st.message() + " (signal " + Quoted(signal.name) + ")");
  }
  return Status::Ok();
}

}  // namespace

Status CheckImportable(const core::Experiment& experiment) {
  const std::string context = "experiment " + Quoted(experiment.info.name);
  for (const core::Sensor& s : experiment.sensors)
    TS_RETURN_IF_ERROR(CheckSeries(s.series, context + " sensor " + Quoted(s.id)));
  for (const core::Signal& s : experiment.signals)
    TS_RETURN_IF_ERROR(CheckSeries(s.series, context + " signal " + Quoted(s.name)));
  return Status::Ok();
}

Result<sqlite::Statement> PrepareTimebaseInsert(sqlite::Connection& db, const std::string& context) {
  return db.Prepare("INSERT INTO timebases (experiment_id, sample_count, times, times_crc32) VALUES (?1, ?2, ?3, ?4)",
                    context + ": inserting a time column");
}

Result<sqlite::Statement> PrepareSensorInsert(sqlite::Connection& db, const std::string& context) {
  return db.Prepare(
      "INSERT INTO sensors (experiment_id, sensor_id, kind, quantity, unit, x_m, y_m, z_m, sample_count, "
      "timebase_id, \"values\", values_crc32) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)",
      context + ": inserting sensors");
}

Result<sqlite::Statement> PrepareSignalInsert(sqlite::Connection& db, const std::string& context) {
  return db.Prepare(
      "INSERT INTO signals (experiment_id, name, sample_count, timebase_id, \"values\", values_crc32) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
      context + ": inserting signals");
}

Status BindSensorColumns(sqlite::Statement& s, std::int64_t experiment_id, const core::Sensor& sensor) {
  TS_RETURN_IF_ERROR(s.BindInt(1, experiment_id));
  TS_RETURN_IF_ERROR(s.BindText(2, sensor.id));
  TS_RETURN_IF_ERROR(s.BindText(3, core::KindName(sensor.kind)));
  TS_RETURN_IF_ERROR(s.BindText(4, core::QuantityName(sensor.quantity)));
  TS_RETURN_IF_ERROR(s.BindText(5, core::UnitOf(sensor.quantity)));
  TS_RETURN_IF_ERROR(s.BindDouble(6, sensor.position.x));
  TS_RETURN_IF_ERROR(s.BindDouble(7, sensor.position.y));
  TS_RETURN_IF_ERROR(s.BindDouble(8, sensor.position.z));
  return Status::Ok();
}

Result<bool> NameTaken(sqlite::Connection& db, const std::string& name, const std::string& context) {
  auto exists = db.Prepare("SELECT 1 FROM experiments WHERE name = ?1", context + ": looking up the name");
  if (!exists.ok()) return exists.status();
  TS_RETURN_IF_ERROR(exists->BindText(1, name));
  return exists->Step();
}

Result<std::int64_t> InsertExperimentHeader(sqlite::Connection& db, const core::ExperimentInfo& info,
                                            core::Range span, std::int64_t imported_at_unix_s,
                                            const std::string& context) {
  auto id = InsertExperimentRow(db, info, span, imported_at_unix_s, context);
  if (!id.ok()) return id.status();
  TS_RETURN_IF_ERROR(InsertRanges(db, info, *id, context));
  TS_RETURN_IF_ERROR(InsertDerivation(db, info, *id, context));
  return id;
}

Status InsertExperiment(sqlite::Connection& db, const core::Experiment& experiment, std::int64_t imported_at_unix_s) {
  const core::ExperimentInfo& info = experiment.info;
  const std::string context = "importing experiment " + Quoted(info.name);

  auto taken = NameTaken(db, info.name, context);
  if (!taken.ok()) return taken.status();
  if (*taken) return Status::AlreadyExists("experiment " + Quoted(info.name) + " already exists");

  auto id = InsertExperimentHeader(db, info, core::RecordSpan(experiment), imported_at_unix_s, context);
  if (!id.ok()) return id.status();

  auto insert_timebase = PrepareTimebaseInsert(db, context);
  if (!insert_timebase.ok()) return insert_timebase.status();
  TimebaseWriter timebases(db, std::move(*insert_timebase), *id);
  TS_RETURN_IF_ERROR(InsertSensors(db, experiment.sensors, *id, timebases, context));
  return InsertSignals(db, experiment.signals, *id, timebases, context);
}

}  // namespace ts::store
