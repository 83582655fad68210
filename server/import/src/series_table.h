// The wide time-series tables of a bundle (readings.csv, signals.csv): a header "time_s,<col>,...",
// then one row per time with a number, an empty cell or NaN (a missing sample) per column.
//
// Checks every rule of FORMAT.md that needs no other file: the first column is time_s, column
// names are present and unique, every row has the header's cell count (a short last line is
// reported as truncated), every cell is empty, NaN or a number that parses fully, and the times
// are finite and strictly increasing. The first broken rule is returned, naming file:line and
// the column. Pure, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ts/status.h"

namespace ts::import {

struct SeriesTable {
  std::vector<std::string> columns;        // header names after time_s
  std::vector<double> times_s;             // one per row
  std::vector<std::vector<float>> values;  // values[column][row], NaN where missing
};

Result<SeriesTable> ReadSeriesTable(const std::filesystem::path& path);

// Writes `table` in the same format (shortest round-trip numbers, NaN as an empty cell).
// REQUIRES: every values[c] has times_s.size() entries.
std::string FormatSeriesTable(const SeriesTable& table);

}  // namespace ts::import
