#include "csv.h"

#include "text_file.h"

namespace ts::import {

Result<std::vector<CsvRecord>> ParseCsv(std::string_view text, const std::filesystem::path& path) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());

  std::vector<CsvRecord> records;
  std::size_t line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    CsvRecord record;
    record.line = line;
    std::string cell;
    bool record_has_text = false;
    bool at_cell_start = true;
    bool ended_by_newline = false;
    while (i < n) {
      char c = text[i];
      if (c == '"' && at_cell_start) {
        const std::size_t quote_line = line;
        ++i;
        bool closed = false;
        while (i < n) {
          if (text[i] == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              cell += '"';
              i += 2;
              continue;
            }
            ++i;
            closed = true;
            break;
          }
          if (text[i] == '\n') ++line;
          cell += text[i++];
        }
        if (!closed) return ErrorAt(path, quote_line, "quoted field is never closed");
        at_cell_start = false;
        record_has_text = true;
        continue;
      }
      if (c == ',') {
        record.cells.push_back(std::move(cell));
        cell.clear();
        at_cell_start = true;
        record_has_text = true;
        ++i;
        continue;
      }
      if (c == '\r' || c == '\n') {
        // CRLF, LF and a lone CR all end the line.
        i += (c == '\r' && i + 1 < n && text[i + 1] == '\n') ? 2 : 1;
        ++line;
        ended_by_newline = true;
        break;
      }
      cell += c;
      at_cell_start = false;
      record_has_text = true;
      ++i;
    }
    if (record_has_text) record.cells.push_back(std::move(cell));
    record.ends_file_mid_line = !ended_by_newline;
    records.push_back(std::move(record));
  }
  return records;
}

std::string CsvField(std::string_view cell) {
  bool needs_quotes =
      !cell.empty() && (cell.front() == ' ' || cell.back() == ' ' || cell.front() == '\t' || cell.back() == '\t');
  for (char c : cell)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') needs_quotes = true;
  if (!needs_quotes) return std::string(cell);
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace ts::import
