#include "fds_devc_csv.h"

#include <cctype>
#include <limits>

#include "csv.h"
#include "numbers.h"
#include "text_file.h"
#include "utf8.h"

namespace ts::import {
namespace {

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

Status CheckRowShape(const CsvRecord& row, std::size_t width, const std::filesystem::path& path) {
  if (row.cells.size() == width) return Status::Ok();
  if (row.cells.empty()) return ErrorAt(path, row.line, "blank line");
  std::string counts = std::to_string(row.cells.size()) + " cells, header has " + std::to_string(width);
  if (row.cells.size() > width) return ErrorAt(path, row.line, "too many cells: " + counts);
  return ErrorAt(path, row.line,
                 "truncated line: " + counts + (row.ends_file_mid_line ? " (the file ends mid-row)" : ""));
}

}  // namespace

Result<DevcTable> ReadDevcCsv(const std::filesystem::path& path, const std::set<std::string>& wanted_ids) {
  Result<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  Result<std::vector<CsvRecord>> parsed = ParseCsv(*text, path);
  if (!parsed.ok()) return parsed.status();
  const std::vector<CsvRecord>& records = *parsed;
  if (records.size() < 2) return ErrorAt(path, 1, "expected a row of units and a row of device IDs");

  const CsvRecord& units = records[0];
  const CsvRecord& ids = records[1];
  if (ids.cells.empty() || !EqualsIgnoringCase(Trim(ids.cells[0]), "Time"))
    return ErrorAt(
        path, ids.line,
        "first column must be Time, found " + (ids.cells.empty() ? std::string("nothing") : Quote(ids.cells[0])));
  const std::size_t width = ids.cells.size();
  if (units.cells.size() != width)
    return ErrorAt(
        path, units.line,
        "the units row has " + std::to_string(units.cells.size()) + " cells, the ID row " + std::to_string(width));

  DevcTable table;
  std::vector<bool> wanted(width, false);
  std::set<std::string> seen;
  for (std::size_t c = 1; c < width; ++c) {
    std::string id(Trim(ids.cells[c]));
    // IDs and units may be quoted in the importer's notes, which are sent as UTF-8 text.
    if (!IsValidUtf8(id) || !IsValidUtf8(units.cells[c]))
      return ErrorAt(path, IsValidUtf8(id) ? units.line : ids.line,
                     "column " + std::to_string(c + 1) + ": not valid UTF-8");
    if (wanted_ids.contains(id)) {
      if (!seen.insert(id).second) return ErrorAt(path, ids.line, "column " + id + ": appears twice");
      wanted[c] = true;
    }
    table.ids.push_back(std::move(id));
    table.units.emplace_back(Trim(units.cells[c]));
  }
  table.values.assign(width - 1, {});

  for (std::size_t r = 2; r < records.size(); ++r) {
    const CsvRecord& row = records[r];
    TS_RETURN_IF_ERROR(CheckRowShape(row, width, path));
    std::optional<double> t = ParseDouble(row.cells[0]);
    if (!t) return ErrorAt(path, row.line, "column Time: " + Quote(row.cells[0]) + " is not a number");
    if (!table.times_s.empty() && !(*t > table.times_s.back()))
      return ErrorAt(path, row.line,
                     "column Time: time " + FormatDouble(*t) + " does not increase (previous " +
                         FormatDouble(table.times_s.back()) + ")");
    table.times_s.push_back(*t);
    table.lines.push_back(row.line);
    for (std::size_t c = 1; c < width; ++c) {
      if (!wanted[c]) continue;
      const std::string& cell = row.cells[c];
      if (IsMissingCell(cell)) {
        table.values[c - 1].push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      std::optional<double> v = ParseDouble(cell);
      if (!v) return ErrorAt(path, row.line, "column " + table.ids[c - 1] + ": " + Quote(cell) + " is not a number");
      table.values[c - 1].push_back(*v);
    }
  }
  return table;
}

}  // namespace ts::import
