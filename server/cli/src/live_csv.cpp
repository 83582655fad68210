#include "live_csv.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

namespace ts::cli {
namespace {

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

std::string_view WithoutCr(std::string_view text) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

// A finite T spelled by the whole cell, as the importer's ParseFloat / ParseDouble (numbers.cpp):
// from_chars after trimming and one leading '+', rounded once from the decimal text.
template <typename T>
std::optional<T> ParseFinite(std::string_view text) {
  text = Trim(text);
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  T value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool IsMissing(std::string_view cell) {
  cell = Trim(cell);
  return cell.empty() || cell == "NaN";
}

}  // namespace

Result<std::vector<std::string>> SplitCsvLine(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        cells.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) return Status::InvalidArgument("a quoted field is not closed on its line");
  return cells;
}

Result<TableReader> TableReader::FromHeader(std::string source, std::string_view header) {
  if (header.starts_with("\xEF\xBB\xBF")) header.remove_prefix(3);
  auto cells = SplitCsvLine(WithoutCr(header));
  if (!cells.ok()) return Status::InvalidArgument(source + ":1: " + cells.status().message());
  if (Trim((*cells)[0]) != "time_s")
    return Status::InvalidArgument(source + ":1: the first column must be time_s, not '" + (*cells)[0] + "'");
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (std::size_t i = 1; i < cells->size(); ++i) {
    std::string name(Trim((*cells)[i]));
    if (name.empty()) return Status::InvalidArgument(source + ":1: column " + std::to_string(i + 1) + " has no name");
    if (!seen.insert(name).second) return Status::InvalidArgument(source + ":1: column " + name + " appears twice");
    columns.push_back(std::move(name));
  }
  return TableReader(std::move(source), std::move(columns));
}

Result<TableRow> TableReader::Row(std::string_view text, std::int64_t line) const {
  const std::string at = source_ + ":" + std::to_string(line) + ": ";
  text = WithoutCr(text);
  if (text.empty()) return Status::InvalidArgument(at + "blank line");
  auto cells = SplitCsvLine(text);
  if (!cells.ok()) return Status::InvalidArgument(at + cells.status().message());
  if (cells->size() != columns_.size() + 1) {
    return Status::InvalidArgument(at + std::to_string(cells->size()) + " cells, header has " +
                                   std::to_string(columns_.size() + 1));
  }
  TableRow row;
  row.line = line;
  const auto time = ParseFinite<double>((*cells)[0]);
  if (!time) return Status::InvalidArgument(at + "column time_s: '" + (*cells)[0] + "' is not a number");
  row.time_s = *time;
  row.values.reserve(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const std::string& cell = (*cells)[c + 1];
    if (IsMissing(cell)) {
      row.values.push_back(std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    const auto value = ParseFinite<float>(cell);
    if (!value) return Status::InvalidArgument(at + "column " + columns_[c] + ": '" + cell + "' is not a number");
    row.values.push_back(*value);
  }
  return row;
}

}  // namespace ts::cli
