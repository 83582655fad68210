// The frame builder: the fields of one experiment at one time on a requested grid, computed by the
// experiment's FieldModel (the same path as scenes, probes and doses: docs/science.md), so that a
// GetFrame reply equals a scene's keyframe of the same fields, grid and method.
//
// Pure functions on domain types (no protobuf, no I/O), thread-safe (the model is only read).
#pragma once

#include <string>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/field_model.h"
#include "ts/core/grid.h"
#include "ts/status.h"

namespace ts::service {

// Whether `sensor` feeds the temperature field: a thermocouple or plate thermometer measuring
// temperature.
bool FeedsTemperature(const core::Sensor& sensor);

// The checked field list: at least one, each a field the model computes (core::ParseField: the
// fields and their "_error" estimates), none twice. An error names the offending field in its
// message and has field "fields".
Result<std::vector<core::Field>> CheckFields(const std::vector<std::string>& fields);

struct FrameSpec {
  double time_s = 0;                // s, finite
  std::vector<core::Field> fields;  // checked by CheckFields
  core::GridSpec grid;              // every n >= 1, at most the service's cell limit
};

struct FieldValues {
  std::string name;
  std::vector<float> values;  // grid.size() values, core::GridSpec::Index order
};

struct Frame {
  double time_s = 0;
  core::GridSpec grid;
  std::vector<FieldValues> fields;  // in the order of FrameSpec::fields
};

// Every field of `spec` from `model`. Errors: the model's (no live temperature sensor at t, a grid
// the core refuses), as its Status.
Result<Frame> BuildFrame(const core::FieldModel& model, const FrameSpec& spec);

}  // namespace ts::service
