// A CSV table written row by row: the benchmark's results, read back by bench/report.py. Fields are
// written as given (callers pass plain numbers and names without commas or quotes). The file is
// flushed when the table is destroyed; an I/O failure shows in ok(). Not thread-safe.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace ts::bench {

class Table {
 public:
  Table(const std::filesystem::path& file, std::initializer_list<std::string> columns);
  // One row; REQUIRES: as many cells as columns.
  void Row(const std::vector<std::string>& cells);
  bool ok() const { return static_cast<bool>(out_); }

 private:
  std::ofstream out_;
  std::size_t columns_;
};

// A number in the shortest form that reads back to the same double ("nan" for NaN).
std::string Num(double v);

}  // namespace ts::bench
