// The frame builder: scalar fields of one experiment at one time on a requested grid. Temperature is
// the seed's method: each temperature sensor sampled at t (linear in time, dropouts left out), then
// core::PileInterpolator (linear in height within a pile, linear along x between piles, clamped),
// evaluated on the requested grid points only.
//
// Pure functions on domain types (no protobuf, no I/O), thread-safe.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/grid.h"
#include "ts/service/request_error.h"

namespace ts::service {

// Every field name of the architecture (one name for one thing across proto, C++, SQL, CLI, docs).
inline constexpr std::array<std::string_view, 7> kFieldNames{
    "temperature", "optical_density", "extinction", "visibility", "o2", "co", "co2"};
// The fields the builder computes today.
inline constexpr std::array<std::string_view, 1> kServedFields{"temperature"};

// Whether `sensor` feeds the temperature field: a thermocouple or plate thermometer measuring
// temperature.
bool FeedsTemperature(const core::Sensor& sensor);

// The checked field list: at least one, each served, none twice. An error names the offending
// field in its message and has field "fields".
Checked<std::vector<std::string>> CheckFields(const std::vector<std::string>& fields);

struct FrameSpec {
  double time_s = 0;                // s, finite
  std::vector<std::string> fields;  // checked by CheckFields
  core::GridSpec grid;              // every n >= 1
};

struct FieldValues {
  std::string name;
  std::vector<float> values;  // grid.size() values, core::GridSpec::Index order; NaN where unknown
};

struct Frame {
  double time_s = 0;
  core::GridSpec grid;
  std::vector<FieldValues> fields;  // in the order of FrameSpec::fields
};

// The temperature field (degC) of `experiment` at `time_s` on `grid`; all NaN when no temperature
// sensor has a finite sample.
core::ScalarField TemperatureField(const core::Experiment& experiment, double time_s, const core::GridSpec& grid);

// Every field of `spec`. kInternal for a field CheckFields would have refused.
Result<Frame> BuildFrame(const core::Experiment& experiment, const FrameSpec& spec);

}  // namespace ts::service
