#include "ts/import/bundle_source.h"

#include <span>
#include <system_error>

#include "bundle_rules.h"
#include "experiment_toml.h"
#include "sensors_csv.h"
#include "series_table.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;

// The first broken rule among the rows of `reader`, read through with every column skipped; Ok
// when there is none. For a refusal found before the rows that must nevertheless come after theirs.
Status FirstRowError(SeriesTableReader& reader) {
  reader.RouteColumns(std::vector<std::size_t>(reader.columns().size(), SeriesTableReader::kSkip));
  TS_RETURN_IF_ERROR(reader.Rewind());
  std::vector<double> times(256);
  for (;;) {
    Result<std::size_t> n = reader.Next(times, {}, times.size());
    if (!n.ok()) return n.status();
    if (*n == 0) return Status::Ok();
  }
}

}  // namespace

// One table of the bundle as the store reads it: batches of rows straight out of the file.
class BundleSource::Table final : public store::RowSource {
 public:
  Table(BundleSource& owner, std::unique_ptr<SeriesTableReader> reader)
      : owner_(owner), reader_(std::move(reader)) {}

  std::size_t row_count_hint() const override { return reader_->rows(); }
  Status Rewind() override { return owner_.Note(reader_->Rewind()); }
  Status Next(store::RowBatch& batch) override {
    Result<std::size_t> n =
        reader_->Next(std::span<double>(batch.times_s.data(), batch.capacity), batch.values, batch.capacity);
    if (!n.ok()) return owner_.Note(n.status());
    batch.rows = *n;
    return Status::Ok();
  }

 private:
  BundleSource& owner_;
  std::unique_ptr<SeriesTableReader> reader_;
};

BundleSource::BundleSource(fs::path dir, core::ExperimentInfo info, std::vector<core::Sensor> sensors,
                           std::unique_ptr<Table> readings)
    : dir_(std::move(dir)), info_(std::move(info)), sensors_(std::move(sensors)), readings_(std::move(readings)) {}

BundleSource::~BundleSource() = default;

Status BundleSource::Note(Status status) {
  if (!status.ok()) failed_ = true;
  return status;
}

Result<std::unique_ptr<BundleSource>> BundleSource::Open(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::NotFound(dir.string() + ": bundle folder not found");
  Result<core::ExperimentInfo> info = ReadExperimentToml(dir / kTomlFile);
  if (!info.ok()) return info.status();
  Result<std::vector<SensorRow>> rows = ReadSensorsCsv(dir / kSensorsFile, info->tunnel);
  if (!rows.ok()) return rows.status();
  auto readings = SeriesTableReader::Open(dir / kReadingsFile);
  if (!readings.ok()) return readings.status();
  Result<std::vector<std::size_t>> sensor_of_column = MatchReadingsColumns(dir, *rows, (*readings)->columns());
  if (!sensor_of_column.ok()) {
    Status row_error = FirstRowError(**readings);
    return row_error.ok() ? sensor_of_column.status() : row_error;
  }
  (*readings)->RouteColumns(std::move(sensor_of_column).value());

  std::vector<core::Sensor> sensors;
  sensors.reserve(rows->size());
  for (SensorRow& row : *rows) sensors.push_back(std::move(row.sensor));
  std::unique_ptr<BundleSource> source(
      new BundleSource(dir, std::move(info).value(), std::move(sensors), nullptr));
  source->readings_ = std::make_unique<Table>(*source, std::move(readings).value());
  return source;
}

store::RowSource& BundleSource::readings() { return *readings_; }

Result<store::SignalTable> BundleSource::Signals() {
  const fs::path path = dir_ / kSignalsFile;
  std::error_code ec;
  if (!fs::exists(path, ec)) return store::SignalTable{};
  auto reader = SeriesTableReader::Open(path);
  if (!reader.ok()) return Note(reader.status());
  if (Status names = CheckSignalNames(path, (*reader)->columns()); !names.ok()) {
    // ReadBundle reads the whole table before it looks at the names.
    Status row_error = FirstRowError(**reader);
    return Note(row_error.ok() ? names : row_error);
  }
  store::SignalTable table;
  table.names = (*reader)->columns();
  signals_ = std::make_unique<Table>(*this, std::move(reader).value());
  table.table = signals_.get();
  return table;
}

}  // namespace ts::import
