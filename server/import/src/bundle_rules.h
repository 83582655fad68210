// The rules of a bundle that tie its files together (docs/formats.md): the file names, how the
// readings' columns match the sensors, and what a signal may be called. Shared by the two ways a
// bundle is read (ReadBundle whole, BundleSource in batches), so that both accept and refuse alike.
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sensors_csv.h"
#include "ts/status.h"

namespace ts::import {

inline constexpr char kTomlFile[] = "experiment.toml";
inline constexpr char kSensorsFile[] = "sensors.csv";
inline constexpr char kReadingsFile[] = "readings.csv";
inline constexpr char kSignalsFile[] = "signals.csv";

bool IsValidSignalName(std::string_view name);

// For each column of readings.csv (`columns`, after time_s), the index in `sensors` of the sensor
// it belongs to. Errors, the first found: a column with no sensor ("DIR/readings.csv:1: column X:
// no sensor X in sensors.csv", in column order), then a sensor with no column ("DIR/sensors.csv:
// LINE: sensor X has no column in readings.csv", in sensor order).
Result<std::vector<std::size_t>> MatchReadingsColumns(const std::filesystem::path& dir,
                                                      const std::vector<SensorRow>& sensors,
                                                      const std::vector<std::string>& columns);

// The first column of signals.csv (at `path`) whose name is not a signal name, as an error naming it.
Status CheckSignalNames(const std::filesystem::path& path, const std::vector<std::string>& columns);

}  // namespace ts::import
