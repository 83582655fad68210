#include "table.h"

#include <cassert>
#include <charconv>
#include <cmath>

namespace ts::bench {

Table::Table(const std::filesystem::path& file, std::initializer_list<std::string> columns)
    : out_(file), columns_(columns.size()) {
  std::string sep;
  for (const auto& c : columns) {
    out_ << sep << c;
    sep = ",";
  }
  out_ << '\n';
}

void Table::Row(const std::vector<std::string>& cells) {
  assert(cells.size() == columns_);
  std::string sep;
  for (const auto& c : cells) {
    out_ << sep << c;
    sep = ",";
  }
  out_ << '\n';
}

std::string Num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace ts::bench
