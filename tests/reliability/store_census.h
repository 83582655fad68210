// A database file as SQLite itself sees it, read with the raw SQLite API (not through the store, so
// that the store's own code is not what checks the store): the result of PRAGMA integrity_check and
// the number of rows in every table. Equal censuses before and after an interrupted import mean the
// import left no row behind. Opening the file recovers a hot WAL, as any reader would.
// Thread-safety: none needed (free functions, one connection each, closed before returning).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "ts/status.h"

namespace ts::testing {

struct StoreCensus {
  std::string integrity;                     // "ok" for a sound file, else SQLite's first complaints
  std::map<std::string, std::int64_t> rows;  // table name -> row count (sqlite_* tables left out)
};

// kIoError naming the file and SQLite's message when it cannot be opened or read.
Result<StoreCensus> TakeCensus(const std::filesystem::path& db_file);

// "table: 12 -> 15" for every table whose count differs; "" when the censuses agree.
std::string RowDifferences(const StoreCensus& expected, const StoreCensus& actual);

}  // namespace ts::testing
