// The wide time-series tables of a bundle (readings.csv, signals.csv): a header "time_s,<col>,...",
// then one row per time with a number, an empty cell or NaN (a missing sample) per column.
//
// Checks every rule of FORMAT.md that needs no other file: the first column is time_s, column
// names are present and unique, every row has the header's cell count (a short last line is
// reported as truncated), every cell is empty, NaN or a number that parses fully, and the times
// are finite and strictly increasing. The first broken rule is returned, naming file:line and
// the column; a quoted field left open anywhere in the file is reported before anything else, and
// the header before any row. Pure functions and single-owner readers: thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "csv_file.h"
#include "ts/status.h"

namespace ts::import {

struct SeriesTable {
  std::vector<std::string> columns;        // header names after time_s
  std::vector<double> times_s;             // one per row
  std::vector<std::vector<float>> values;  // values[column][row], NaN where missing
};

// A series table read a batch of rows at a time, checked as it goes, never held whole: what it
// holds is one CsvFile's buffer and one row. Owned and used by one thread at a time.
class SeriesTableReader {
 public:
  // A column whose values are checked but not handed out (RouteColumns).
  static constexpr std::size_t kSkip = std::numeric_limits<std::size_t>::max();

  // Opens `path` and reads it through once for its shape: a quoted field left open, the header
  // (checked), the number of rows. Errors as ReadSeriesTable's for those rules.
  static Result<std::unique_ptr<SeriesTableReader>> Open(const std::filesystem::path& path,
                                                         std::size_t read_bytes = CsvFile::kReadBytes);

  const std::filesystem::path& path() const { return file_->path(); }
  // The header's names after time_s.
  const std::vector<std::string>& columns() const { return columns_; }
  // The records after the header: the rows Next hands out in all when none is refused.
  std::size_t rows() const { return rows_; }

  // Where Next puts each column: column c (0-based after time_s) into series slots[c], or nowhere
  // (kSkip). Initially column c into series c. REQUIRES: slots.size() == columns().size().
  void RouteColumns(std::vector<std::size_t> slots) { slots_ = std::move(slots); }

  // Reads and checks up to times.size() more rows: row r's time into times[r], and the value of
  // column c into values[slot * stride + r] (NaN where missing). How many rows it read; 0 at the
  // end. The first broken rule is the error, and the reader is not to be read on after one.
  // REQUIRES: stride >= times.size(), values.size() >= (largest slot + 1) * stride.
  Result<std::size_t> Next(std::span<double> times, std::span<float> values, std::size_t stride);
  // Back to the first row, to be read again (the header is not checked again).
  Status Rewind();

 private:
  SeriesTableReader(std::unique_ptr<CsvFile> file, std::vector<std::string> columns, std::size_t rows);

  std::unique_ptr<CsvFile> file_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
  std::vector<std::size_t> slots_;
  CsvRecordView record_;
  // The time of the row read last, and its line: times must increase from one call to the next.
  bool have_previous_ = false;
  double previous_time_ = 0;
  std::size_t previous_line_ = 0;
};

// The whole table, read with a SeriesTableReader.
Result<SeriesTable> ReadSeriesTable(const std::filesystem::path& path);

// Writes `table` in the same format (shortest round-trip numbers, NaN as an empty cell).
// REQUIRES: every values[c] has times_s.size() entries.
std::string FormatSeriesTable(const SeriesTable& table);

}  // namespace ts::import
