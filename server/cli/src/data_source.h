// Where the CLI's answers come from (ClientSource: a server, or the server's service in this
// process on a database file). Every source returns the same
// representation of each answer (the core's answer structs, a store summary, an
// ExperimentDescription), so the printers, and therefore the output, cannot tell them apart.
//
// Not thread-safe: one command uses one source from one thread. Failure: every call returns a
// Status whose message is the one line the user sees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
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

// Where a live experiment's data ended: "on the data up to t = until_s" (proto DataExtent).
struct LiveExtent {
  double until_s = 0;     // s, the newest row (experiment time)
  std::int64_t rows = 0;  // rows stored
  double reaches_s = 0;   // s, the latest time the question asked about (answers only)
};

// What a live experiment has stored so far (proto LiveState).
struct LiveRecording {
  double late_window_s = 0;  // s: a row may arrive this far behind the newest of its table
  LiveExtent readings, signals;
};

// An experiment in the list: its summary, and whether it is still being recorded.
struct ListedExperiment {
  store::ExperimentSummary summary;
  bool live = false;
};

// An answer, and on a live experiment the data it was computed on.
template <typename Answer>
struct OnData {
  Answer answer;
  std::optional<LiveExtent> live;  // set when the experiment was live
};

// What `info` prints: everything an experiment's metadata carries.
struct ExperimentDescription {
  core::ExperimentInfo info;
  std::vector<SensorDescription> sensors;
  std::vector<std::string> signals;  // names
  // The measured quantities' correlations calibrated to the sensors (default interpolation method):
  // o2, co, co2, extinction; empty when the source could not give them.
  std::vector<core::QuantityCalibration> calibration;
  std::optional<LiveRecording> live;  // set while the experiment is being recorded
};

// A probe's values, one vector per question field, and where each field's values come from
// (core::FieldSourceName).
struct ProbeAnswer {
  core::PointValues values;
  std::vector<std::string> sources;
  std::optional<LiveExtent> live;  // set when the experiment was live
};

class DataSource {
 public:
  virtual ~DataSource() = default;

  // "in FILE" or "on HOST:PORT", for messages such as "no experiments in FILE".
  virtual std::string Where() const = 0;
  virtual Result<std::vector<ListedExperiment>> List() = 0;
  virtual Result<ExperimentDescription> Describe(const std::string& experiment) = 0;
  virtual Result<ProbeAnswer> Probe(const ProbeQuestion& question) = 0;
  virtual Result<OnData<core::VisibilityAnswer>> Visibility(const VisibilityQuestion& question) = 0;
  virtual Result<OnData<core::DoseAnswer>> Dose(const DoseQuestion& question) = 0;
  virtual Result<OnData<core::SweepAnswer>> Sweep(const SweepQuestion& question) = 0;
  virtual Result<core::Sensor> Series(const SeriesQuestion& question) = 0;

 protected:
  DataSource() = default;
};

}  // namespace ts::cli
