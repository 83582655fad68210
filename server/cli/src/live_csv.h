// The rows of a bundle-format table (readings.csv, signals.csv: `time_s` first, then one column per
// sensor or signal; docs/formats.md) read one line at a time, as the feeders (`ingest`, `replay`)
// send them. A cell is read as the importer reads it, so that rows sent live store the same bits as
// an import of the file: a number (blanks around it and a leading '+' allowed; "inf", "nan", "12abc"
// refused), or a missing sample (empty, or exactly "NaN"). Errors name the file, line and column in
// the importer's words ("readings.csv:6: column TC_214_B: 'abc' is not a number"). Quoted fields
// are taken, but a field that spans lines is not (a logger does not write one). Pure; thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::cli {

// One data row: its time and one value per column after time_s (NaN: missing).
struct TableRow {
  std::int64_t line = 0;
  double time_s = 0;
  std::vector<float> values;
};

class TableReader {
 public:
  // The header (line 1 of `source`, a UTF-8 byte-order mark and a CR at its end allowed): time_s
  // first, then the columns, each named once.
  static Result<TableReader> FromHeader(std::string source, std::string_view header);

  // Line `line` of the file, without its line end (a CR left at its end is dropped).
  Result<TableRow> Row(std::string_view text, std::int64_t line) const;

  const std::string& source() const { return source_; }
  // The columns after time_s, in the file's order.
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  TableReader(std::string source, std::vector<std::string> columns)
      : source_(std::move(source)), columns_(std::move(columns)) {}

  std::string source_;
  std::vector<std::string> columns_;
};

// The cells of one CSV line (quotes removed; "" inside quotes is a quote). kInvalidArgument when a
// quote is left open.
Result<std::vector<std::string>> SplitCsvLine(std::string_view line);

}  // namespace ts::cli
