// sensors.csv of a bundle: one sensor per row under the exact header
// "id,kind,quantity,unit,x_m,y_m,z_m". Checks unique well-formed ids, a known kind, a known
// quantity with its one unit, a kind that measures the quantity, and a finite position inside
// the tunnel box. Errors read "path:line: field <name>: what". Pure, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::import {

inline constexpr std::string_view kSensorsHeader = "id,kind,quantity,unit,x_m,y_m,z_m";

struct SensorRow {
  core::Sensor sensor;  // series left empty
  std::size_t line = 0;
};

Result<std::vector<SensorRow>> ReadSensorsCsv(const std::filesystem::path& path, const core::Tunnel& tunnel);

// The text of sensors.csv for `sensors` (positions in shortest round-trip form).
std::string FormatSensorsCsv(const std::vector<core::Sensor>& sensors);

// Whether `id` fits the sensor id pattern [A-Za-z0-9_.:-]+.
bool IsValidSensorId(std::string_view id);

}  // namespace ts::import
