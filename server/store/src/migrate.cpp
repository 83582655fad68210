#include "migrate.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "db_sql.h"
#include "series_blob.h"

namespace ts::store {
namespace {

struct Migration {
  int version = 0;
  std::string_view name;
  std::string_view sql;
};

// The embedded files as migrations, sorted by number. Their names are NNN_name.sql and their
// numbers run 1, 2, 3 ... without gaps: anything else is a build mistake, reported as kInternal.
Result<std::vector<Migration>> EmbeddedMigrations() {
  std::vector<Migration> out;
  for (const auto& file : ts::db_sql::Files()) {
    Migration m{0, file.name, file.data};
    const char* first = file.name.data();
    const char* last = first + file.name.size();
    const auto [end, ec] = std::from_chars(first, last, m.version);
    if (ec != std::errc() || end == first || end == last || *end != '_' || !file.name.ends_with(".sql"))
      return Status::Internal("embedded migration '" + std::string(file.name) + "' is not named NNN_name.sql");
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(), [](const Migration& a, const Migration& b) { return a.version < b.version; });
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].version != static_cast<int>(i) + 1)
      return Status::Internal("embedded migrations must be numbered 1, 2, 3 ... without gaps; found '" +
                              std::string(out[i].name) + "' at position " + std::to_string(i + 1));
  return out;
}

Result<int> CurrentVersion(sqlite::Connection& db, const std::string& context) {
  auto stmt = db.Prepare("SELECT COALESCE(MAX(version), 0) FROM schema_version", context + ": reading schema_version");
  if (!stmt.ok()) return stmt.status();
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  return static_cast<int>(stmt->Int(0));
}

// ts_crc32(blob): the CRC-32 of a blob (series_blob.h), NULL for anything else. Migration 002 uses
// it to give the rows stored before it their checksums.
void Crc32Function(sqlite3_context* context, int /*argc*/, sqlite3_value** argv) {
  if (sqlite3_value_type(argv[0]) != SQLITE_BLOB) {
    sqlite3_result_null(context);
    return;
  }
  const auto* data = static_cast<const std::byte*>(sqlite3_value_blob(argv[0]));
  const auto size = static_cast<std::size_t>(sqlite3_value_bytes(argv[0]));
  sqlite3_result_int64(context, Crc32(std::span<const std::byte>(data, data == nullptr ? 0 : size)));
}

Status RegisterFunctions(sqlite::Connection& db, const std::string& context) {
  const int rc = sqlite3_create_function_v2(db.get(), "ts_crc32", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr,
                                            Crc32Function, nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) return sqlite::ErrorStatus(db.get(), rc, context + ": registering ts_crc32");
  return Status::Ok();
}

std::int64_t UnixNow() {
  return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

int NewestSchemaVersion() { return static_cast<int>(ts::db_sql::Files().size()); }

Result<int> StoredSchemaVersion(sqlite::Connection& db, const std::filesystem::path& file) {
  const std::string context = "reading the schema version of database '" + file.string() + "'";
  auto table =
      db.Prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'", context);
  if (!table.ok()) return table.status();
  auto row = table->Step();
  if (!row.ok()) return row.status();
  if (table->Int(0) == 0) return 0;
  return CurrentVersion(db, context);
}

Result<int> Migrate(sqlite::Connection& db, const std::filesystem::path& file) {
  const std::string context = "migrating database '" + file.string() + "'";
  auto migrations = EmbeddedMigrations();
  if (!migrations.ok()) return migrations.status();

  TS_RETURN_IF_ERROR(RegisterFunctions(db, context));
  // The runner's own bookkeeping, so that the migrations themselves hold only the schema.
  TS_RETURN_IF_ERROR(db.Exec(
      "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, applied_at INTEGER NOT NULL)",
      context + ": creating schema_version"));

  auto version = CurrentVersion(db, context);
  if (!version.ok()) return version.status();
  const int newest = migrations->empty() ? 0 : migrations->back().version;
  if (*version > newest)
    return Status::InvalidArgument("database '" + file.string() + "' has schema version " + std::to_string(*version) +
                                   ", newer than this build of tunnelsight knows (" + std::to_string(newest) +
                                   "): use a newer tunnelsight, or restore a backup of " + "schema " +
                                   std::to_string(newest) + " or older (tunnelsight --db FILE restore BACKUP)");

  for (const Migration& m : *migrations) {
    if (m.version <= *version) continue;
    const std::string what = context + ": applying " + std::string(m.name);
    auto tx = sqlite::Transaction::Begin(db, sqlite::Transaction::Mode::kWrite, what);
    if (!tx.ok()) return tx.status();
    // Another process may have migrated between our read and our write lock: read again under it.
    auto locked_version = CurrentVersion(db, what);
    if (!locked_version.ok()) return locked_version.status();
    if (*locked_version >= m.version) continue;
    TS_RETURN_IF_ERROR(db.Exec(m.sql, what));
    auto record = db.Prepare("INSERT INTO schema_version (version, applied_at) VALUES (?1, ?2)", what);
    if (!record.ok()) return record.status();
    TS_RETURN_IF_ERROR(record->BindInt(1, m.version));
    TS_RETURN_IF_ERROR(record->BindInt(2, UnixNow()));
    TS_RETURN_IF_ERROR(record->Run());
    TS_RETURN_IF_ERROR(tx->Commit());
  }
  return CurrentVersion(db, context);
}

}  // namespace ts::store
