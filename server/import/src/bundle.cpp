#include "ts/import/bundle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "bundle_rules.h"
#include "experiment_toml.h"
#include "sensors_csv.h"
#include "series_table.h"
#include "text_file.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;

// Matches readings columns to sensors both ways and hands each sensor its series.
Status AttachReadings(const fs::path& dir, const std::vector<SensorRow>& rows, SeriesTable& table,
                      std::vector<core::Sensor>& sensors) {
  Result<std::vector<std::size_t>> sensor_of_column = MatchReadingsColumns(dir, rows, table.columns);
  if (!sensor_of_column.ok()) return sensor_of_column.status();
  std::vector<std::size_t> column_of_sensor(rows.size());
  for (std::size_t c = 0; c < sensor_of_column->size(); ++c) column_of_sensor[(*sensor_of_column)[c]] = c;

  sensors.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    core::Sensor sensor = rows[i].sensor;
    sensor.series.times_s = table.times_s;
    sensor.series.values = std::move(table.values[column_of_sensor[i]]);
    sensors.push_back(std::move(sensor));
  }
  return Status::Ok();
}

Status ReadSignals(const fs::path& dir, std::vector<core::Signal>& signals) {
  const fs::path path = dir / kSignalsFile;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::Ok();
  Result<SeriesTable> table = ReadSeriesTable(path);
  if (!table.ok()) return table.status();
  TS_RETURN_IF_ERROR(CheckSignalNames(path, table->columns));
  for (std::size_t c = 0; c < table->columns.size(); ++c)
    signals.push_back({table->columns[c], {table->times_s, std::move(table->values[c])}});
  return Status::Ok();
}

// REQUIRES of WriteBundle, checked so that a bundle is never written that ReadBundle would refuse
// for reasons the writer controls (ids, names, series shapes).
Status CheckSeries(const core::Series& s, std::string_view what) {
  if (s.times_s.size() != s.values.size())
    return Status::InvalidArgument(std::string(what) + ": " + std::to_string(s.times_s.size()) + " times but " +
                                   std::to_string(s.values.size()) + " values");
  for (std::size_t i = 0; i < s.times_s.size(); ++i) {
    if (!std::isfinite(s.times_s[i])) return Status::InvalidArgument(std::string(what) + ": a time is not finite");
    if (i > 0 && !(s.times_s[i] > s.times_s[i - 1]))
      return Status::InvalidArgument(std::string(what) + ": times do not increase strictly");
  }
  return Status::Ok();
}

Status CheckWritable(const core::Experiment& e) {
  if (!IsValidExperimentName(e.info.name))
    return Status::InvalidArgument("experiment name " + Quote(e.info.name) + " is not [a-z0-9_-]+");
  std::set<std::string_view> ids;
  for (const core::Sensor& s : e.sensors) {
    if (!IsValidSensorId(s.id)) return Status::InvalidArgument("sensor id " + Quote(s.id) + " is not [A-Za-z0-9_.:-]+");
    if (!ids.insert(s.id).second) return Status::InvalidArgument("sensor id " + s.id + " appears twice");
    TS_RETURN_IF_ERROR(CheckSeries(s.series, "sensor " + s.id));
  }
  std::set<std::string_view> names;
  for (const core::Signal& s : e.signals) {
    if (!IsValidSignalName(s.name))
      return Status::InvalidArgument("signal name " + Quote(s.name) + " is not [a-z0-9_]+");
    if (!names.insert(s.name).second) return Status::InvalidArgument("signal " + s.name + " appears twice");
    TS_RETURN_IF_ERROR(CheckSeries(s.series, "signal " + s.name));
  }
  return Status::Ok();
}

// The wide table of `series`: the union of their times, NaN where a series has no sample.
SeriesTable Widen(const std::vector<std::pair<std::string, const core::Series*>>& series) {
  SeriesTable table;
  for (const auto& [name, s] : series) table.times_s.insert(table.times_s.end(), s->times_s.begin(), s->times_s.end());
  std::sort(table.times_s.begin(), table.times_s.end());
  table.times_s.erase(std::unique(table.times_s.begin(), table.times_s.end()), table.times_s.end());
  for (const auto& [name, s] : series) {
    table.columns.push_back(name);
    std::vector<float> column(table.times_s.size(), std::numeric_limits<float>::quiet_NaN());
    std::size_t j = 0;
    for (std::size_t i = 0; i < s->times_s.size(); ++i) {
      while (table.times_s[j] < s->times_s[i]) ++j;  // present: the union holds every time
      column[j] = s->values[i];
    }
    table.values.push_back(std::move(column));
  }
  return table;
}

// experiment.toml into `info`, then sensors.csv checked against its tunnel: what every reading of a
// bundle starts with.
Result<std::vector<SensorRow>> ReadInfoAndSensors(const fs::path& dir, core::ExperimentInfo& info) {
  Result<core::ExperimentInfo> read = ReadExperimentToml(dir / kTomlFile);
  if (!read.ok()) return read.status();
  info = std::move(read).value();
  return ReadSensorsCsv(dir / kSensorsFile, info.tunnel);
}

}  // namespace

Result<core::Experiment> ReadBundle(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::NotFound(dir.string() + ": bundle folder not found");
  core::Experiment experiment;
  Result<std::vector<SensorRow>> rows = ReadInfoAndSensors(dir, experiment.info);
  if (!rows.ok()) return rows.status();
  Result<SeriesTable> readings = ReadSeriesTable(dir / kReadingsFile);
  if (!readings.ok()) return readings.status();
  TS_RETURN_IF_ERROR(AttachReadings(dir, *rows, *readings, experiment.sensors));
  TS_RETURN_IF_ERROR(ReadSignals(dir, experiment.signals));
  return experiment;
}

Result<core::Experiment> ReadBundleHeader(const fs::path& dir, const std::vector<std::string>& signals,
                                          const fs::path& signals_source) {
  core::Experiment experiment;
  Result<std::vector<SensorRow>> rows = ReadInfoAndSensors(dir, experiment.info);
  if (!rows.ok()) return rows.status();
  for (const SensorRow& row : *rows) experiment.sensors.push_back(row.sensor);
  TS_RETURN_IF_ERROR(CheckSignalNames(signals_source, signals));
  for (const std::string& name : signals) experiment.signals.push_back({name, {}});
  return experiment;
}

Status WriteBundle(const core::Experiment& experiment, const fs::path& dir) {
  TS_RETURN_IF_ERROR(CheckWritable(experiment));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::IoError(dir.string() + ": cannot create folder: " + ec.message());

  std::vector<std::pair<std::string, const core::Series*>> readings;
  for (const core::Sensor& s : experiment.sensors) readings.emplace_back(s.id, &s.series);
  std::vector<std::pair<std::string, const core::Series*>> signals;
  for (const core::Signal& s : experiment.signals) signals.emplace_back(s.name, &s.series);

  TS_RETURN_IF_ERROR(WriteTextFile(dir / kTomlFile, FormatExperimentToml(experiment.info)));
  TS_RETURN_IF_ERROR(WriteTextFile(dir / kSensorsFile, FormatSensorsCsv(experiment.sensors)));
  TS_RETURN_IF_ERROR(WriteTextFile(dir / kReadingsFile, FormatSeriesTable(Widen(readings))));
  if (!signals.empty()) return WriteTextFile(dir / kSignalsFile, FormatSeriesTable(Widen(signals)));
  // A stale signals.csv from an earlier export would otherwise be read back as this experiment's.
  fs::remove(dir / kSignalsFile, ec);
  if (ec) return Status::IoError((dir / kSignalsFile).string() + ": cannot remove: " + ec.message());
  return Status::Ok();
}

}  // namespace ts::import
