#include "store_census.h"

#include <sqlite3.h>

#include <memory>
#include <vector>

namespace ts::testing {
namespace {

struct CloseDb {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct Finalize {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};

// Every row of `sql`'s first column as text.
Result<std::vector<std::string>> Column(sqlite3* db, const std::string& sql, const std::string& file) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) {
    return Status::IoError(file + ": " + sql + ": " + sqlite3_errmsg(db));
  }
  std::unique_ptr<sqlite3_stmt, Finalize> stmt(raw);
  std::vector<std::string> out;
  int rc;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
    const unsigned char* text = sqlite3_column_text(raw, 0);
    out.emplace_back(text ? reinterpret_cast<const char*>(text) : "");
  }
  if (rc != SQLITE_DONE) return Status::IoError(file + ": " + sql + ": " + sqlite3_errmsg(db));
  return out;
}

}  // namespace

Result<StoreCensus> TakeCensus(const std::filesystem::path& db_file) {
  const std::string file = db_file.string();
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr);
  std::unique_ptr<sqlite3, CloseDb> db(raw);
  if (rc != SQLITE_OK) return Status::IoError(file + ": cannot open: " + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  StoreCensus census;
  auto integrity = Column(raw, "PRAGMA integrity_check", file);
  if (!integrity.ok()) return integrity.status();
  for (const auto& line : *integrity) census.integrity += (census.integrity.empty() ? "" : "; ") + line;
  auto tables = Column(raw, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'", file);
  if (!tables.ok()) return tables.status();
  for (const auto& table : *tables) {
    auto count = Column(raw, "SELECT count(*) FROM \"" + table + "\"", file);
    if (!count.ok()) return count.status();
    census.rows[table] = count->empty() ? 0 : std::stoll(count->front());
  }
  return census;
}

std::string RowDifferences(const StoreCensus& expected, const StoreCensus& actual) {
  std::string out;
  auto note = [&](const std::string& table, std::int64_t a, std::int64_t b) {
    out += (out.empty() ? "" : ", ") + table + ": " + std::to_string(a) + " -> " + std::to_string(b);
  };
  for (const auto& [table, n] : expected.rows) {
    const auto it = actual.rows.find(table);
    const std::int64_t m = it == actual.rows.end() ? -1 : it->second;
    if (m != n) note(table, n, m);
  }
  for (const auto& [table, m] : actual.rows) {
    if (!expected.rows.count(table)) note(table, -1, m);
  }
  return out;
}

}  // namespace ts::testing
