// CSV records as data loggers, spreadsheets and FDS write them: comma-separated, optional UTF-8
// BOM, LF or CRLF line ends, fields optionally in double quotes ("" is a quote inside one; a
// quoted field may span lines). Also the quoting a writer needs to produce such fields.
//
// One scanner (CsvScanner) splits records for both readers: ParseCsv over a whole text, and
// CsvFile (csv_file.h) over a file read in pieces, so both accept exactly the same input.
// Pure functions and single-owner objects, no shared state: thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::import {

struct CsvRecord {
  std::size_t line = 0;             // 1-based line on which the record starts
  std::vector<std::string> cells;   // empty for a blank line
  bool ends_file_mid_line = false;  // the file ended without a line break after this record
};

// A record whose cells are views, into the text scanned or into the scanner that scanned it.
struct CsvRecordView {
  std::size_t line = 0;
  std::vector<std::string_view> cells;  // empty for a blank line
  bool ends_file_mid_line = false;
};

// Splits one record at a time out of a text that may be only the part of a file read so far.
class CsvScanner {
 public:
  enum class Outcome {
    kRecord,     // `out` holds the record; `pos` and `line` moved past it
    kEnd,        // `pos` is at the end of the file: no more records
    kNeedMore,   // the record (or a line end or quote after it) goes on past `text`: scan again with more
    kOpenQuote,  // the file ends inside a quoted field that starts on open_quote_line()
  };

  // Scans the record starting at `pos` of `text`, whose line number is `line`. `text_ends_file`:
  // nothing follows `text` in the file. The views in `out` stay valid until the next Scan and
  // while `text` does. On anything but kRecord, `pos` and `line` are left as they were.
  Outcome Scan(std::string_view text, bool text_ends_file, std::size_t& pos, std::size_t& line, CsvRecordView& out);
  std::size_t open_quote_line() const { return open_quote_line_; }

 private:
  struct CellRef {
    std::size_t begin = 0, size = 0;
    bool in_scratch = false;  // a quoted cell, unescaped into scratch_
  };
  std::string scratch_;
  std::vector<CellRef> refs_;
  std::size_t open_quote_line_ = 0;
};

// Splits `text` into records. The only error is a quote left open at the end of the file;
// messages name `path` and the line where the quoted field starts.
Result<std::vector<CsvRecord>> ParseCsv(std::string_view text, const std::filesystem::path& path);

// `cell` as a CSV field: unchanged, or in double quotes when it holds a comma, quote, line break
// or leading/trailing blank.
std::string CsvField(std::string_view cell);

}  // namespace ts::import
