#include "series_table.h"

#include <cmath>
#include <limits>
#include <set>

#include "csv.h"
#include "numbers.h"
#include "text_file.h"

namespace ts::import {
namespace {

constexpr float kMissing = std::numeric_limits<float>::quiet_NaN();

Status CheckHeader(const CsvRecord& header, const std::filesystem::path& path) {
  if (header.cells.empty() || header.cells[0] != "time_s") {
    std::string found = header.cells.empty() ? std::string("nothing") : Quote(header.cells[0]);
    return ErrorAt(path, header.line, "first column must be time_s, found " + found);
  }
  std::set<std::string_view> seen;
  for (std::size_t c = 1; c < header.cells.size(); ++c) {
    const std::string& name = header.cells[c];
    if (name.empty()) return ErrorAt(path, header.line, "column " + std::to_string(c + 1) + " has no name");
    if (name == "time_s" || !seen.insert(name).second)
      return ErrorAt(path, header.line, "column " + name + ": duplicate column");
  }
  return Status::Ok();
}

Status CheckShape(const CsvRecord& row, std::size_t header_cells, const std::filesystem::path& path) {
  if (row.cells.empty()) return ErrorAt(path, row.line, "blank line");
  if (row.cells.size() == header_cells) return Status::Ok();
  std::string counts = std::to_string(row.cells.size()) + " cells, header has " + std::to_string(header_cells);
  if (row.cells.size() > header_cells) return ErrorAt(path, row.line, "too many cells: " + counts);
  std::string why = "truncated line: " + counts;
  if (row.ends_file_mid_line) why += " (the file ends mid-row)";
  return ErrorAt(path, row.line, why);
}

}  // namespace

Result<SeriesTable> ReadSeriesTable(const std::filesystem::path& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  Result<std::vector<CsvRecord>> records = ParseCsv(*text, path);
  if (!records.ok()) return records.status();
  if (records->empty()) return ErrorAt(path, 1, "file is empty (expected a header starting with time_s)");

  const CsvRecord& header = records->front();
  TS_RETURN_IF_ERROR(CheckHeader(header, path));
  const std::size_t width = header.cells.size();

  SeriesTable table;
  table.columns.assign(header.cells.begin() + 1, header.cells.end());
  table.values.assign(width - 1, {});
  const std::size_t rows = records->size() - 1;
  table.times_s.reserve(rows);
  for (auto& column : table.values) column.reserve(rows);

  std::size_t previous_line = 0;
  for (std::size_t r = 1; r < records->size(); ++r) {
    const CsvRecord& row = (*records)[r];
    TS_RETURN_IF_ERROR(CheckShape(row, width, path));

    const std::string& time_cell = row.cells[0];
    if (Trim(time_cell).empty()) return ErrorAt(path, row.line, "column time_s: time is missing");
    std::optional<double> t = ParseDouble(time_cell);
    if (!t) return ErrorAt(path, row.line, "column time_s: " + Quote(time_cell) + " is not a finite number");
    if (!table.times_s.empty()) {
      double prev = table.times_s.back();
      if (*t == prev)
        return ErrorAt(
            path, row.line,
            "column time_s: time " + FormatDouble(*t) + " repeats the time of line " + std::to_string(previous_line));
      if (*t < prev)
        return ErrorAt(path, row.line,
                       "column time_s: time " + FormatDouble(*t) + " does not increase (previous " +
                           FormatDouble(prev) + " at line " + std::to_string(previous_line) + ")");
    }
    table.times_s.push_back(*t);
    previous_line = row.line;

    for (std::size_t c = 1; c < width; ++c) {
      const std::string& cell = row.cells[c];
      if (IsMissingCell(cell)) {
        table.values[c - 1].push_back(kMissing);
        continue;
      }
      std::optional<float> v = ParseFloat(cell);
      if (!v) {
        std::string_view why = ParseDouble(cell) ? " is out of the float32 range" : " is not a number";
        return ErrorAt(path, row.line, "column " + table.columns[c - 1] + ": " + Quote(cell) + std::string(why));
      }
      table.values[c - 1].push_back(*v);
    }
  }
  return table;
}

std::string FormatSeriesTable(const SeriesTable& table) {
  std::string out = "time_s";
  for (const std::string& name : table.columns) out += "," + CsvField(name);
  out += '\n';
  for (std::size_t r = 0; r < table.times_s.size(); ++r) {
    out += FormatDouble(table.times_s[r]);
    for (const auto& column : table.values) {
      out += ',';
      if (!std::isnan(column[r])) out += FormatFloat(column[r]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace ts::import
