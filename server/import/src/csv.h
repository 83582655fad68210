// CSV records as data loggers, spreadsheets and FDS write them: comma-separated, optional UTF-8
// BOM, LF or CRLF line ends, fields optionally in double quotes ("" is a quote inside one; a
// quoted field may span lines). Also the quoting a writer needs to produce such fields.
// Pure functions, thread-safe.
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

// Splits `text` into records. The only error is a quote left open at the end of the file;
// messages name `path` and the line where the quoted field starts.
Result<std::vector<CsvRecord>> ParseCsv(std::string_view text, const std::filesystem::path& path);

// `cell` as a CSV field: unchanged, or in double quotes when it holds a comma, quote, line break
// or leading/trailing blank.
std::string CsvField(std::string_view cell);

}  // namespace ts::import
