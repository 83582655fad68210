// The streaming benchmark's experiment: a real bundle resampled onto a regular time grid, so that a
// scene has many keyframes (the data's own sample times) at an even spacing, and a database holding
// it. Pure resampling plus one store import; thread-safe (no state).
#pragma once

#include <filesystem>
#include <string>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

struct ResampleSpec {
  std::string name;    // the new experiment's name
  double from_s = 0;   // first sample time
  double to_s = 0;     // last sample time (included when on the step)
  double step_s = 1;   // > 0
};

// `source` with every sensor's and signal's series resampled at from_s, from_s + step_s, ... to_s:
// linear in time between the two source samples around each instant, NaN where the source has no
// value there (outside its record, or a dropout on either side). Info is kept, renamed to
// `spec.name`. kInvalidArgument for a bad spec.
Result<core::Experiment> Resample(const core::Experiment& source, const ResampleSpec& spec);

// Reads the bundle in `bundle_dir`, resamples it and imports it into a new database `db_file`.
// The number of sample times of the stored experiment.
Result<std::size_t> MakeDenseDatabase(const std::filesystem::path& bundle_dir, const ResampleSpec& spec,
                                      const std::filesystem::path& db_file);

}  // namespace ts::bench
