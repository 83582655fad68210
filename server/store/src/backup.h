// The one backup writer of ts_store: the CLI's backup (ts/store/backup.h), the restore's copy and
// the copy Open makes before it migrates an older schema all go through it. Internal to ts_store.
//
// REQUIRES: no other thread uses `source` during the call (the store calls it while opening).
// Failure: errors name the source and the copy; a failed copy leaves no file behind.
#pragma once

#include <filesystem>

#include "sqlite.h"
#include "ts/status.h"
#include "ts/store/backup.h"

namespace ts::store {

// Copies the main database of `source` (named `source_name` in messages) into `out`: every page
// in one read transaction of `source` into "<out>.partial" (sqlite3_backup_step(-1)), then
// journal_mode DELETE (the copy is one self-contained file), integrity_check, fsync, and a rename
// into place (a link when !replace_existing, so an `out` made meanwhile is not overwritten).
Result<BackupReport> WriteBackup(sqlite::Connection& source, const std::filesystem::path& source_name,
                                 const std::filesystem::path& out, bool replace_existing);

}  // namespace ts::store
