// The migration runner: brings a database to the newest schema of the migrations embedded from db/.
// Internal to ts_store; REQUIRES: no other thread uses `db` during the call.
#pragma once

#include <filesystem>

#include "sqlite.h"
#include "ts/status.h"

namespace ts::store {

// The newest schema version this build knows (the highest migration number).
int NewestSchemaVersion();

// The version of the schema the database on `db` holds: MAX(version) of its schema_version table,
// 0 when it has none yet (a new or adopted empty file). Reads only.
Result<int> StoredSchemaVersion(sqlite::Connection& db, const std::filesystem::path& file);

// Applies every embedded migration newer than the database's version, in number order, each in its
// own write transaction together with its `schema_version` row (version, applied_at unix seconds).
// Returns the version reached. A database already at a newer version than this build is refused,
// naming `file`; a failed migration leaves the database at the version before it. Registers the SQL
// functions the migrations use (ts_crc32) on `db` first.
Result<int> Migrate(sqlite::Connection& db, const std::filesystem::path& file);

}  // namespace ts::store
