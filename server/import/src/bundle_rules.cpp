#include "bundle_rules.h"

#include <map>
#include <set>

#include "text_file.h"

namespace ts::import {

bool IsValidSignalName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

Result<std::vector<std::size_t>> MatchReadingsColumns(const std::filesystem::path& dir,
                                                      const std::vector<SensorRow>& sensors,
                                                      const std::vector<std::string>& columns) {
  std::map<std::string_view, std::size_t> sensor_of;
  for (std::size_t i = 0; i < sensors.size(); ++i) sensor_of.emplace(sensors[i].sensor.id, i);
  std::vector<std::size_t> slots;
  slots.reserve(columns.size());
  for (const std::string& column : columns) {
    auto it = sensor_of.find(column);
    if (it == sensor_of.end())
      return ErrorAt(dir / kReadingsFile, 1, "column " + column + ": no sensor " + column + " in sensors.csv");
    slots.push_back(it->second);
  }
  const std::set<std::string_view> present(columns.begin(), columns.end());
  for (const SensorRow& row : sensors)
    if (!present.contains(row.sensor.id))
      return ErrorAt(dir / kSensorsFile, row.line, "sensor " + row.sensor.id + " has no column in readings.csv");
  return slots;
}

Status CheckSignalNames(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  for (const std::string& name : columns)
    if (!IsValidSignalName(name))
      return ErrorAt(path, 1, "column " + Quote(name) + ": signal names are lower case letters, digits and '_'");
  return Status::Ok();
}

}  // namespace ts::import
