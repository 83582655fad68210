#include "series_table.h"

#include <cmath>
#include <limits>
#include <set>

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

Status CheckShape(const CsvRecordView& row, std::size_t header_cells, const std::filesystem::path& path) {
  if (row.cells.empty()) return ErrorAt(path, row.line, "blank line");
  if (row.cells.size() == header_cells) return Status::Ok();
  std::string counts = std::to_string(row.cells.size()) + " cells, header has " + std::to_string(header_cells);
  if (row.cells.size() > header_cells) return ErrorAt(path, row.line, "too many cells: " + counts);
  std::string why = "truncated line: " + counts;
  if (row.ends_file_mid_line) why += " (the file ends mid-row)";
  return ErrorAt(path, row.line, why);
}

std::vector<std::size_t> Identity(std::size_t n) {
  std::vector<std::size_t> slots(n);
  for (std::size_t c = 0; c < n; ++c) slots[c] = c;
  return slots;
}

}  // namespace

SeriesTableReader::SeriesTableReader(std::unique_ptr<CsvFile> file, std::vector<std::string> columns, std::size_t rows)
    : file_(std::move(file)), columns_(std::move(columns)), rows_(rows), slots_(Identity(columns_.size())) {}

Result<std::unique_ptr<SeriesTableReader>> SeriesTableReader::Open(const std::filesystem::path& path,
                                                                   std::size_t read_bytes) {
  auto file = CsvFile::Open(path, read_bytes);
  if (!file.ok()) return file.status();
  // The whole file first, as a reader of the whole text would: a quoted field left open anywhere
  // is the error before the header's and the rows'.
  CsvRecordView view;
  CsvRecord header;
  std::size_t records = 0;
  for (;;) {
    Result<bool> more = (*file)->Next(view);
    if (!more.ok()) return more.status();
    if (!*more) break;
    if (records++ == 0) {
      header.line = view.line;
      header.cells.assign(view.cells.begin(), view.cells.end());
    }
  }
  if (records == 0) return ErrorAt(path, 1, "file is empty (expected a header starting with time_s)");
  TS_RETURN_IF_ERROR(CheckHeader(header, path));
  std::vector<std::string> columns(header.cells.begin() + 1, header.cells.end());
  std::unique_ptr<SeriesTableReader> reader(new SeriesTableReader(std::move(file).value(), std::move(columns), records - 1));
  TS_RETURN_IF_ERROR(reader->Rewind());
  return reader;
}

Status SeriesTableReader::Rewind() {
  TS_RETURN_IF_ERROR(file_->Rewind());
  have_previous_ = false;
  Result<bool> header = file_->Next(record_);  // checked when the reader was opened
  if (!header.ok()) return header.status();
  return Status::Ok();
}

Result<std::size_t> SeriesTableReader::Next(std::span<double> times, std::span<float> values, std::size_t stride) {
  const std::filesystem::path& path = file_->path();
  const std::size_t width = columns_.size() + 1;
  std::size_t r = 0;
  while (r < times.size()) {
    Result<bool> more = file_->Next(record_);
    if (!more.ok()) return more.status();
    if (!*more) break;
    const CsvRecordView& row = record_;
    TS_RETURN_IF_ERROR(CheckShape(row, width, path));

    const std::string_view time_cell = row.cells[0];
    if (Trim(time_cell).empty()) return ErrorAt(path, row.line, "column time_s: time is missing");
    std::optional<double> t = ParseDouble(time_cell);
    if (!t) return ErrorAt(path, row.line, "column time_s: " + Quote(time_cell) + " is not a finite number");
    if (have_previous_) {
      if (*t == previous_time_)
        return ErrorAt(path, row.line,
                       "column time_s: time " + FormatDouble(*t) + " repeats the time of line " +
                           std::to_string(previous_line_));
      if (*t < previous_time_)
        return ErrorAt(path, row.line,
                       "column time_s: time " + FormatDouble(*t) + " does not increase (previous " +
                           FormatDouble(previous_time_) + " at line " + std::to_string(previous_line_) + ")");
    }
    times[r] = *t;
    have_previous_ = true;
    previous_time_ = *t;
    previous_line_ = row.line;

    for (std::size_t c = 1; c < width; ++c) {
      const std::string_view cell = row.cells[c];
      float value = kMissing;
      if (!IsMissingCell(cell)) {
        std::optional<float> v = ParseFloat(cell);
        if (!v) {
          std::string_view why = ParseDouble(cell) ? " is out of the float32 range" : " is not a number";
          return ErrorAt(path, row.line, "column " + columns_[c - 1] + ": " + Quote(cell) + std::string(why));
        }
        value = *v;
      }
      const std::size_t slot = slots_[c - 1];
      if (slot != kSkip) values[slot * stride + r] = value;
    }
    ++r;
  }
  return r;
}

Result<SeriesTable> ReadSeriesTable(const std::filesystem::path& path) {
  auto reader = SeriesTableReader::Open(path);
  if (!reader.ok()) return reader.status();
  SeriesTable table;
  table.columns = (*reader)->columns();
  const std::size_t columns = table.columns.size();
  const std::size_t rows = (*reader)->rows();
  table.times_s.reserve(rows);
  table.values.assign(columns, {});
  for (auto& column : table.values) column.reserve(rows);

  constexpr std::size_t kBatchRows = 1024;
  std::vector<double> times(kBatchRows);
  std::vector<float> values(kBatchRows * columns);
  for (;;) {
    Result<std::size_t> n = (*reader)->Next(times, values, kBatchRows);
    if (!n.ok()) return n.status();
    if (*n == 0) break;
    table.times_s.insert(table.times_s.end(), times.begin(), times.begin() + static_cast<std::ptrdiff_t>(*n));
    for (std::size_t c = 0; c < columns; ++c) {
      const auto first = values.begin() + static_cast<std::ptrdiff_t>(c * kBatchRows);
      table.values[c].insert(table.values[c].end(), first, first + static_cast<std::ptrdiff_t>(*n));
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
