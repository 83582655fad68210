// The CSV route format: a header of x_m,y_m,z_m[,t_s], then one row of numbers per waypoint.
#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>

#include "csv.h"
#include "numbers.h"
#include "route_formats.h"
#include "text_file.h"
#include "ts/import/route.h"

namespace ts::import {
namespace {

constexpr std::array<std::string_view, 4> kColumns = {"x_m", "y_m", "z_m", "t_s"};
constexpr std::string_view kHeaders = "x_m,y_m,z_m or x_m,y_m,z_m,t_s";

bool IsBlank(const CsvRecord& record) {
  return record.cells.empty() || (record.cells.size() == 1 && Trim(record.cells[0]).empty());
}

// ParseCsv holds every record in memory at once, so a file with too many rows is refused first,
// counting lines that hold anything but blanks (line ends as ParseCsv counts them).
Status CheckRowCount(std::string_view text, const std::filesystem::path& path) {
  std::size_t line = 1, filled = 0;
  bool has_text = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      ++line;
      has_text = false;
    } else if (c != ' ' && c != '\t' && !has_text) {
      has_text = true;
      if (++filled > kMaxRouteWaypoints + 1)  // the header and the waypoints
        return Status(StatusCode::kResourceExhausted,
                      ErrorAt(path, line, "more than " + std::to_string(kMaxRouteWaypoints) + " waypoints").message());
    }
  }
  return Status::Ok();
}

// The number of columns (3 or 4) the header names, or nothing.
std::optional<std::size_t> HeaderColumns(const CsvRecord& header) {
  const std::size_t n = header.cells.size();
  if (n != 3 && n != 4) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i)
    if (Trim(header.cells[i]) != kColumns[i]) return std::nullopt;
  return n;
}

std::string Joined(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i > 0 ? "," : "") + std::string(Trim(cells[i]));
  return out;
}

}  // namespace

Result<std::vector<core::Waypoint>> ParseRouteCsv(std::string_view text, std::string_view name) {
  const std::filesystem::path path{std::string(name)};
  TS_RETURN_IF_ERROR(CheckRowCount(text, path));
  Result<std::vector<CsvRecord>> records = ParseCsv(text, path);
  if (!records.ok()) return records.status();

  auto row = std::find_if_not(records->begin(), records->end(), IsBlank);
  if (row == records->end()) return ErrorAt(path, 0, "empty file, expected a header " + std::string(kHeaders));
  const std::optional<std::size_t> columns = HeaderColumns(*row);
  if (!columns) return ErrorAt(path, row->line, "header must be " + std::string(kHeaders) + ", got " + Quote(Joined(row->cells)));
  const std::size_t header_line = row->line;
  const bool timed = *columns == 4;

  std::vector<core::Waypoint> waypoints;
  for (++row; row != records->end(); ++row) {
    if (IsBlank(*row)) continue;
    if (row->cells.size() != *columns)
      return ErrorAt(path, row->line,
                     "expected " + std::to_string(*columns) + " fields as the header has, got " +
                         std::to_string(row->cells.size()));
    std::array<double, 4> v{};
    for (std::size_t i = 0; i < *columns; ++i) {
      const std::string_view cell = Trim(row->cells[i]);
      const std::string field = "field " + std::string(kColumns[i]) + ": ";
      if (cell.empty()) return ErrorAt(path, row->line, field + "missing value");
      const std::optional<double> value = ParseDouble(cell);
      if (!value) return ErrorAt(path, row->line, field + Quote(cell) + " is not a number");
      v[i] = *value;
    }
    core::Waypoint waypoint{{v[0], v[1], v[2]}, std::nullopt};
    if (timed) {
      if (!waypoints.empty() && v[3] < *waypoints.back().time_s)
        return ErrorAt(path, row->line, "field t_s: " + TimeBeforePrevious(v[3], *waypoints.back().time_s));
      waypoint.time_s = v[3];
    }
    waypoints.push_back(waypoint);
  }
  if (waypoints.empty()) return ErrorAt(path, header_line, "no waypoints below the header");
  return waypoints;
}

}  // namespace ts::import
