// An experiment bundle (tunnelsight-bundle/1, docs/formats.md) handed to the store piece by piece
// (store::ExperimentStore::ImportFrom), so that importing it holds one batch of rows, not the
// bundle: experiment.toml and sensors.csv are read whole (one row per sensor), readings.csv and
// signals.csv a batch of rows at a time, each read through as often as the store asks.
//
// It checks what ReadBundle checks and refuses with the same one-line message for the same bundle
// ("/data/x/readings.csv:6: column TC_214_B: 'abc' is not a number"), the first problem found in
// the same order: experiment.toml, sensors.csv, readings.csv, the match of its columns with the
// sensors, signals.csv. Owned and driven by one thread at a time.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"
#include "ts/store/experiment_source.h"

namespace ts::import {

class BundleSource final : public store::ExperimentSource {
 public:
  // Reads and checks experiment.toml and sensors.csv, reads readings.csv through once for its shape
  // and header, and matches its columns with the sensors. When the match fails, readings.csv's
  // rows are checked first (their error comes before the match's, as with ReadBundle).
  static Result<std::unique_ptr<BundleSource>> Open(const std::filesystem::path& dir);
  ~BundleSource() override;

  const core::ExperimentInfo& info() const override { return info_; }
  const std::vector<core::Sensor>& sensors() const override { return sensors_; }
  store::RowSource& readings() override;
  // signals.csv when the bundle has one (read through once for its shape and header now, its
  // names checked); no table otherwise.
  Result<store::SignalTable> Signals() override;

  // Whether an error the store returned came from this bundle (bad input, a failed read) rather
  // than from the store itself.
  bool failed() const { return failed_; }

 private:
  class Table;
  BundleSource(std::filesystem::path dir, core::ExperimentInfo info, std::vector<core::Sensor> sensors,
               std::unique_ptr<Table> readings);
  // `status`, noted as the bundle's when it is an error.
  Status Note(Status status);

  std::filesystem::path dir_;
  core::ExperimentInfo info_;
  std::vector<core::Sensor> sensors_;
  std::unique_ptr<Table> readings_;
  std::unique_ptr<Table> signals_;
  bool failed_ = false;
};

}  // namespace ts::import
