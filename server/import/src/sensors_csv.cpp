#include "sensors_csv.h"

#include <cctype>
#include <set>

#include "csv.h"
#include "numbers.h"
#include "text_file.h"

namespace ts::import {
namespace {

constexpr std::size_t kColumns = 7;

std::string JoinCells(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

class RowReader {
 public:
  RowReader(const std::filesystem::path& path, const core::Tunnel& tunnel) : path_(path), tunnel_(tunnel) {}

  Result<core::Sensor> Read(const CsvRecord& row) {
    if (row.cells.size() != kColumns)
      return ErrorAt(path_, row.line,
                     std::to_string(row.cells.size()) + " cells, expected " + std::to_string(kColumns));
    core::Sensor s;
    s.id = row.cells[0];
    if (!IsValidSensorId(s.id))
      return Field(row, "id", "bad id " + Quote(s.id) + " (letters, digits, '_', '.', ':', '-')");
    if (!ids_.insert(s.id).second) return Field(row, "id", "duplicate id " + s.id);

    std::optional<core::SensorKind> kind = core::ParseKind(row.cells[1]);
    if (!kind) return Field(row, "kind", "unknown kind " + Quote(row.cells[1]));
    std::optional<core::Quantity> quantity = core::ParseQuantity(row.cells[2]);
    if (!quantity) return Field(row, "quantity", "unknown quantity " + Quote(row.cells[2]));
    std::string_view unit = core::UnitOf(*quantity);
    if (row.cells[3] != unit)
      return Field(row, "unit",
                   "unknown unit " + Quote(row.cells[3]) + " for quantity " + row.cells[2] + " (expected " +
                       std::string(unit) + ")");
    if (!core::KindMeasures(*kind, *quantity))
      return Field(row, "quantity", "a " + row.cells[1] + " does not measure " + row.cells[2]);
    s.kind = *kind;
    s.quantity = *quantity;

    double* coords[3] = {&s.position.x, &s.position.y, &s.position.z};
    const char* names[3] = {"x_m", "y_m", "z_m"};
    for (std::size_t i = 0; i < 3; ++i) {
      std::optional<double> v = ParseDouble(row.cells[4 + i]);
      if (!v) return Field(row, names[i], Quote(row.cells[4 + i]) + " is not a number");
      *coords[i] = *v;
    }
    if (!tunnel_.Contains(s.position)) {
      return Field(row, "x_m/y_m/z_m",
                   "sensor " + s.id + " at (" + row.cells[4] + ", " + row.cells[5] + ", " + row.cells[6] +
                       ") is outside the tunnel box (0..L, -W/2..W/2, 0..H)");
    }
    return s;
  }

 private:
  Status Field(const CsvRecord& row, std::string_view field, const std::string& what) const {
    return ErrorAt(path_, row.line, "field " + std::string(field) + ": " + what);
  }

  const std::filesystem::path& path_;
  const core::Tunnel& tunnel_;
  std::set<std::string> ids_;
};

}  // namespace

bool IsValidSensorId(std::string_view id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == ':' || c == '-')) return false;
  return true;
}

Result<std::vector<SensorRow>> ReadSensorsCsv(const std::filesystem::path& path, const core::Tunnel& tunnel) {
  Result<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  Result<std::vector<CsvRecord>> records = ParseCsv(*text, path);
  if (!records.ok()) return records.status();
  if (records->empty())
    return ErrorAt(path, 1, "file is empty (expected the header " + std::string(kSensorsHeader) + ")");
  const CsvRecord& header = records->front();
  if (JoinCells(header.cells) != kSensorsHeader)
    return ErrorAt(path, header.line,
                   "header must be " + std::string(kSensorsHeader) + ", found " + Quote(JoinCells(header.cells)));

  RowReader reader(path, tunnel);
  std::vector<SensorRow> out;
  out.reserve(records->size() - 1);
  for (std::size_t r = 1; r < records->size(); ++r) {
    const CsvRecord& row = (*records)[r];
    if (row.cells.empty()) return ErrorAt(path, row.line, "blank line");
    Result<core::Sensor> sensor = reader.Read(row);
    if (!sensor.ok()) return sensor.status();
    out.push_back({std::move(sensor).value(), row.line});
  }
  return out;
}

std::string FormatSensorsCsv(const std::vector<core::Sensor>& sensors) {
  std::string out(kSensorsHeader);
  out += '\n';
  for (const core::Sensor& s : sensors) {
    out += CsvField(s.id) + "," + std::string(core::KindName(s.kind)) + "," +
           std::string(core::QuantityName(s.quantity)) + "," + std::string(core::UnitOf(s.quantity)) + "," +
           FormatDouble(s.position.x) + "," + FormatDouble(s.position.y) + "," + FormatDouble(s.position.z) + "\n";
  }
  return out;
}

}  // namespace ts::import
