// CASE_devc.csv, FDS's device output: a row of units, a row of quoted IDs (the first "Time"),
// then one row per output time of Fortran E numbers (" 2.0000000E+001").
//
// Only the columns asked for are converted, so that a damaged column of a device that is not
// imported does not stop the import; every row's cell count and the time column are always
// checked. Errors read "path:line: column <ID>: what". Pure, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "ts/status.h"

namespace ts::import {

struct DevcTable {
  std::vector<std::string> ids;    // column IDs after Time
  std::vector<std::string> units;  // unit of each of those columns (trimmed)
  std::vector<double> times_s;
  std::vector<std::size_t> lines;  // the file line of each time's row, for errors found later
  std::vector<std::vector<double>> values;  // values[column][row] for wanted columns, NaN where
                                            // empty or NaN; empty for the others
};

Result<DevcTable> ReadDevcCsv(const std::filesystem::path& path, const std::set<std::string>& wanted_ids);

}  // namespace ts::import
