// Where the CLI's answers come from (ClientSource: a server, or the server's service in this
// process on a database file). Every source returns the same
// representation of each answer (the core's answer structs, a store summary, an
// ExperimentDescription), so the printers, and therefore the output, cannot tell them apart.
//
// Not thread-safe: one command uses one source from one thread. Failure: every call returns a
// Status whose message is the one line the user sees.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "questions.h"
#include "ts/core/experiment.h"
#include "ts/core/field_model.h"
#include "ts/core/gas_calibration.h"
#include "ts/core/queries.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::cli {

struct SensorDescription {
  std::string id, kind, quantity, unit;  // the names used everywhere ("thermocouple", "temperature", "C")
  core::Vec3 position;
  std::size_t sample_count = 0;   // samples in the series, missing ones included
  std::size_t missing_count = 0;  // of which missing
};

// What `info` prints: everything an experiment's metadata carries.
struct ExperimentDescription {
  core::ExperimentInfo info;
  std::vector<SensorDescription> sensors;
  std::vector<std::string> signals;  // names
  // The measured quantities' correlations calibrated to the sensors (default interpolation method):
  // o2, co, co2, extinction; empty when the source could not give them.
  std::vector<core::QuantityCalibration> calibration;
};

// A probe's values, one vector per question field, and where each field's values come from
// (core::FieldSourceName).
struct ProbeAnswer {
  core::PointValues values;
  std::vector<std::string> sources;
};

class DataSource {
 public:
  virtual ~DataSource() = default;

  // "in FILE" or "on HOST:PORT", for messages such as "no experiments in FILE".
  virtual std::string Where() const = 0;
  virtual Result<std::vector<store::ExperimentSummary>> List() = 0;
  virtual Result<ExperimentDescription> Describe(const std::string& experiment) = 0;
  virtual Result<ProbeAnswer> Probe(const ProbeQuestion& question) = 0;
  virtual Result<core::VisibilityAnswer> Visibility(const VisibilityQuestion& question) = 0;
  virtual Result<core::DoseAnswer> Dose(const DoseQuestion& question) = 0;
  virtual Result<core::SweepAnswer> Sweep(const SweepQuestion& question) = 0;
  virtual Result<core::Sensor> Series(const SeriesQuestion& question) = 0;

 protected:
  DataSource() = default;
};

}  // namespace ts::cli
