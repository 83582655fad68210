#include "csv.h"

#include "text_file.h"

namespace ts::import {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

bool EndsCell(char c) { return c == ',' || c == '\r' || c == '\n'; }

}  // namespace

CsvScanner::Outcome CsvScanner::Scan(std::string_view text, bool text_ends_file, std::size_t& pos, std::size_t& line,
                                     CsvRecordView& out) {
  const std::size_t n = text.size();
  std::size_t i = pos;
  std::size_t ln = line;
  if (i >= n) return text_ends_file ? Outcome::kEnd : Outcome::kNeedMore;
  scratch_.clear();
  refs_.clear();
  bool record_has_text = false;
  bool ended_by_newline = false;
  for (;;) {
    // At the start of a cell.
    if (i < n && text[i] == '"') {
      const std::size_t quote_line = ln;
      const std::size_t begin = scratch_.size();
      ++i;
      bool closed = false;
      while (i < n) {
        const char c = text[i];
        if (c == '"') {
          // A quote is doubled ("") or closes the field: the next byte says which.
          if (i + 1 >= n && !text_ends_file) return Outcome::kNeedMore;
          if (i + 1 < n && text[i + 1] == '"') {
            scratch_ += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        if (c == '\n') ++ln;
        scratch_ += c;
        ++i;
      }
      if (!closed) {
        if (!text_ends_file) return Outcome::kNeedMore;
        open_quote_line_ = quote_line;
        return Outcome::kOpenQuote;
      }
      record_has_text = true;
      // What follows the closing quote belongs to the cell too, literally (a quote included).
      while (i < n && !EndsCell(text[i])) scratch_ += text[i++];
      refs_.push_back({begin, scratch_.size() - begin, true});
    } else {
      const std::size_t begin = i;
      while (i < n && !EndsCell(text[i])) ++i;
      if (i > begin) record_has_text = true;
      refs_.push_back({begin, i - begin, false});
    }
    if (i >= n) {
      if (!text_ends_file) return Outcome::kNeedMore;
      break;  // the file ends mid-record
    }
    const char c = text[i];
    if (c == ',') {
      record_has_text = true;
      ++i;
      continue;
    }
    // CRLF, LF and a lone CR all end the line; a CR at the end of the text may be half a CRLF.
    if (c == '\r' && i + 1 >= n && !text_ends_file) return Outcome::kNeedMore;
    i += (c == '\r' && i + 1 < n && text[i + 1] == '\n') ? 2 : 1;
    ++ln;
    ended_by_newline = true;
    break;
  }
  out.line = line;
  out.ends_file_mid_line = !ended_by_newline;
  out.cells.clear();
  // A line with no text at all (not even a comma) is a blank line: no cells.
  if (record_has_text) {
    for (const CellRef& r : refs_)
      out.cells.push_back(r.in_scratch ? std::string_view(scratch_).substr(r.begin, r.size) : text.substr(r.begin, r.size));
  }
  pos = i;
  line = ln;
  return Outcome::kRecord;
}

Result<std::vector<CsvRecord>> ParseCsv(std::string_view text, const std::filesystem::path& path) {
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  std::vector<CsvRecord> records;
  CsvScanner scanner;
  CsvRecordView view;
  std::size_t pos = 0;
  std::size_t line = 1;
  for (;;) {
    const CsvScanner::Outcome outcome = scanner.Scan(text, /*text_ends_file=*/true, pos, line, view);
    if (outcome == CsvScanner::Outcome::kOpenQuote)
      return ErrorAt(path, scanner.open_quote_line(), "quoted field is never closed");
    if (outcome != CsvScanner::Outcome::kRecord) break;  // kEnd: the whole text is one file
    CsvRecord record;
    record.line = view.line;
    record.cells.assign(view.cells.begin(), view.cells.end());
    record.ends_file_mid_line = view.ends_file_mid_line;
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
