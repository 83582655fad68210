// Backups of the experiment store's database, taken while a server serves it, and their restore
// (docs/store.md, "Backup and restore"). A backup is SQLite's online backup of every page inside
// one read transaction of the source: the database as of one instant, however many writes follow,
// checked with PRAGMA integrity_check and put in place by a rename, so OUT is never seen half made.
//
// Thread-safety: the functions share no state; each opens connections of its own. A backup of a
// file that a server serves runs beside it (WAL: readers do not wait for the writer, nor it for
// them). Failure: errors are values naming the file; a failed backup leaves no OUT (its partial
// file is removed), a failed restore leaves the database file as it was.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "ts/status.h"

namespace ts::store {

// What a backup copied, and what the copy was found to hold.
struct BackupReport {
  std::filesystem::path file;  // the copy
  int experiments = 0;         // experiments in the copy (live ones included)
  int schema_version = 0;      // the copy's schema version
  std::int64_t pages = 0;
  std::uint64_t bytes = 0;  // pages x page size: the copy's size
  double seconds = 0;       // the copy and its check, wall clock
  std::string integrity;    // PRAGMA integrity_check of the copy: "ok"
};

struct BackupOptions {
  bool replace_existing = false;  // false: an existing `out` is refused (kAlreadyExists)
};

// Copies the tunnelsight database `db_file` into `out`: written as "<out>.partial", checked
// (integrity_check "ok", else kIoError with its first findings), synced and renamed into place.
// Refused, naming the file: a missing `db_file` (kNotFound), one that is not a tunnelsight
// database (kInvalidArgument), `out` the database itself, an existing `out` unless
// options.replace_existing (kAlreadyExists), an `out` that is open as a database ("<out>-wal"
// beside it), a "<out>.partial" another backup is writing (kUnavailable).
Result<BackupReport> Backup(const std::filesystem::path& db_file, const std::filesystem::path& out,
                            const BackupOptions& options = {});

// A backup file found fit to restore.
struct BackupCheck {
  int experiments = 0;
  int schema_version = 0;
  std::uint64_t bytes = 0;
};

// Reads `backup` only: kInvalidArgument naming it when it is not an SQLite file, not a tunnelsight
// database, of a schema newer than this build, or fails integrity_check.
Result<BackupCheck> CheckBackup(const std::filesystem::path& backup);

struct RestoreReport {
  BackupCheck backup;  // what was restored
  // Where the database file that was replaced is kept ("<db_file>.before-restore"); none when
  // there was no database file.
  std::optional<std::filesystem::path> kept;
};

// Replaces `db_file` with the database in `backup` (CheckBackup first). Refused while a server
// holds "<db_file>.lock" (kUnavailable, as ExclusiveLock says), while any other process has
// `db_file` open (kUnavailable), and when "<db_file>.before-restore" exists (kAlreadyExists).
// The copy is written beside `db_file`, synced and renamed over it; the file it replaces stays,
// whole (its WAL checkpointed into it first), as "<db_file>.before-restore". On any error
// `db_file` is left holding what it held.
Result<RestoreReport> Restore(const std::filesystem::path& backup, const std::filesystem::path& db_file);

// "<db_file>.schema-N.bak": the backup Open makes before migrating a database of schema N.
std::filesystem::path MigrationBackupPath(const std::filesystem::path& db_file, int from_version);

}  // namespace ts::store
