// Reading and writing experiment bundles (tunnelsight-bundle/1, docs/formats.md): a folder with
// experiment.toml, sensors.csv, readings.csv and an optional signals.csv.
//
// Failure: every error is a Status whose one-line message names the file, the line and the
// column or field, e.g. "/data/x/readings.csv:6: column TC_214_B: 'abc' is not a number".
// The whole bundle is read and validated before anything is returned. Thread-safe (no state).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::import {

// Reads and validates the bundle in `dir`.
Result<core::Experiment> ReadBundle(const std::filesystem::path& dir);

// What a live experiment starts from (docs/cli.md, "Live experiments"): the bundle's
// experiment.toml and sensors.csv, checked as ReadBundle checks them (readings.csv is not read),
// and the signal names it will carry, checked as signals.csv's header would be (`signals_source`
// names them in errors). The sensors' and signals' series are empty.
Result<core::Experiment> ReadBundleHeader(const std::filesystem::path& dir, const std::vector<std::string>& signals,
                                          const std::filesystem::path& signals_source);

// Writes `experiment` as a bundle into `dir` (created if missing; existing bundle files are
// replaced). Reading it back with ReadBundle gives identical series (times and float32 values).
Status WriteBundle(const core::Experiment& experiment, const std::filesystem::path& dir);

}  // namespace ts::import
