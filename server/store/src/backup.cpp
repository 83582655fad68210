#include "backup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <utility>

#include "migrate.h"
#include "side_files.h"
#include "sqlite_experiment_store.h"

namespace ts::store {
namespace {

namespace fs = std::filesystem;

std::string Quoted(const fs::path& file) { return "'" + file.string() + "'"; }

std::string Errno(int error) { return std::strerror(error); }

bool Exists(const fs::path& file) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(file, ec));
}

// A rename or link is durable only once the directory holding the name is synced.
Status SyncDirectory(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return Status::IoError("opening folder " + Quoted(dir) + " to sync it: " + Errno(errno));
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) return Status::IoError("syncing folder " + Quoted(dir) + ": " + Errno(error));
  return Status::Ok();
}

// "<out>.partial", owned by this writer: flock(LOCK_EX) on it tells a second writer of the same
// `out` to stay away, and lets a partial file left by a killed writer be reused. Removed at
// destruction unless installed. SQLite opens the same path itself; this descriptor must outlive
// that connection (closing any descriptor of a file drops the process's POSIX locks on it).
class PartialFile {
 public:
  static Result<PartialFile> Create(const fs::path& out) {
    const fs::path path = WithSuffix(out, ".partial");
    for (int attempt = 0; attempt < 3; ++attempt) {
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
      if (fd < 0) return Status::IoError("cannot write " + Quoted(path) + ": " + Errno(errno));
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        ::close(fd);
        if (error == EWOULDBLOCK)
          return Status::Unavailable("another backup is writing " + Quoted(path) +
                                     ": wait for it, or give another file");
        return Status::IoError("cannot lock " + Quoted(path) + ": " + Errno(error));
      }
      // The writer before us may have renamed the file into place between our open and our lock:
      // go on only while the name is still the file locked.
      struct stat held {
      }, named{};
      if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
          held.st_dev == named.st_dev) {
        if (::ftruncate(fd, 0) != 0) {
          const int error = errno;
          ::close(fd);
          return Status::IoError("cannot empty " + Quoted(path) + ": " + Errno(error));
        }
        // A partial file left by a killed writer may have left its journal too.
        std::error_code ignored;
        fs::remove(WithSuffix(path, "-journal"), ignored);
        return PartialFile(path, fd);
      }
      ::close(fd);
    }
    return Status::Unavailable("another backup keeps replacing " + Quoted(path) +
                               ": wait for it, or give another file");
  }

  PartialFile(PartialFile&& other) noexcept : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}
  PartialFile& operator=(PartialFile&&) = delete;
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  ~PartialFile() {
    if (fd_ < 0) return;
    std::error_code ignored;
    fs::remove(path_, ignored);  // not installed: removed while still locked
    fs::remove(WithSuffix(path_, "-journal"), ignored);
    ::close(fd_);
  }

  const fs::path& path() const { return path_; }

  // The mode bits of `like` (a database being replaced keeps its permissions); best effort.
  void CopyModeOf(const fs::path& like) {
    struct stat st {};
    if (::stat(like.c_str(), &st) == 0) (void)::fchmod(fd_, st.st_mode & 07777);
  }

  // Syncs the file and puts it in place as `out`: a rename (replacing what is there) or, when
  // !replace, a link that fails if `out` exists; then syncs the folder.
  Status Install(const fs::path& out, bool replace) {
    if (::fsync(fd_) != 0) return Status::IoError("syncing " + Quoted(path_) + ": " + Errno(errno));
    if (replace) {
      if (::rename(path_.c_str(), out.c_str()) != 0)
        return Status::IoError("renaming " + Quoted(path_) + " to " + Quoted(out) + ": " + Errno(errno));
    } else {
      if (::link(path_.c_str(), out.c_str()) != 0) {
        const int error = errno;
        if (error == EEXIST) return Status::AlreadyExists(Quoted(out) + " exists (made meanwhile): not replacing it");
        return Status::IoError("linking " + Quoted(path_) + " to " + Quoted(out) + ": " + Errno(error));
      }
      ::unlink(path_.c_str());
    }
    ::close(std::exchange(fd_, -1));
    return SyncDirectory(out);
  }

 private:
  PartialFile(fs::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  fs::path path_;
  int fd_ = -1;
};

Result<std::int64_t> QueryInt(sqlite::Connection& db, const char* sql, const std::string& what) {
  auto stmt = db.Prepare(sql, what);
  if (!stmt.ok()) return stmt.status();
  auto row = stmt->Step();
  if (!row.ok()) return row.status();
  return *row ? stmt->Int(0) : 0;
}

// PRAGMA integrity_check: "ok", or its first findings joined by "; ".
Result<std::string> IntegrityCheck(sqlite::Connection& db, const std::string& what) {
  auto stmt = db.Prepare("PRAGMA integrity_check(5)", what + ": integrity_check");
  if (!stmt.ok()) return stmt.status();
  std::string findings;
  TS_RETURN_IF_ERROR(stmt->ForEachRow([&] {
    if (!findings.empty()) findings += "; ";
    findings += stmt->Text(0);
    return Status::Ok();
  }));
  return findings;
}

// The schema version of the tunnelsight database on `db`; kInvalidArgument naming `file` when it
// holds no schema_version table (another program's database, or none).
Result<int> TunnelsightVersion(sqlite::Connection& db, const fs::path& file, const std::string& what) {
  auto has_table =
      QueryInt(db, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'", what);
  if (!has_table.ok()) return has_table.status();
  if (*has_table == 0)
    return Status::InvalidArgument(Quoted(file) + " is not a tunnelsight database (no schema_version table)");
  auto version = QueryInt(db, "SELECT COALESCE(MAX(version), 0) FROM schema_version", what);
  if (!version.ok()) return version.status();
  return static_cast<int>(*version);
}

// Copies `source` into the empty file `dest` and checks the copy: the figures of BackupReport.
Result<BackupReport> CopyInto(sqlite::Connection& source, const fs::path& source_name, const fs::path& dest) {
  const std::string what = "backing up " + Quoted(source_name) + " into " + Quoted(dest);
  const auto start = std::chrono::steady_clock::now();
  BackupReport report;
  {
    auto copy = sqlite::Connection::Open(dest, sqlite::Connection::Mode::kReadWrite);
    if (!copy.ok()) return copy.status();
    {
      // One read transaction around the whole copy: every page comes from one snapshot, and the
      // writes of others meanwhile (WAL) neither wait for it nor make it start again.
      auto tx = sqlite::Transaction::Begin(source, sqlite::Transaction::Mode::kRead, what);
      if (!tx.ok()) return tx.status();
      auto started = QueryInt(source, "SELECT COUNT(*) FROM sqlite_master", what + " (starting its read)");
      if (!started.ok()) return started.status();
      sqlite3_backup* backup = sqlite3_backup_init(copy->get(), "main", source.get(), "main");
      if (backup == nullptr) return sqlite::ErrorStatus(copy->get(), sqlite3_errcode(copy->get()), what);
      const int stepped = sqlite3_backup_step(backup, -1);
      report.pages = sqlite3_backup_pagecount(backup);
      const int finished = sqlite3_backup_finish(backup);
      if (stepped != SQLITE_DONE) return sqlite::ErrorStatus(nullptr, stepped, what);
      if (finished != SQLITE_OK) return sqlite::ErrorStatus(copy->get(), finished, what);
      TS_RETURN_IF_ERROR(tx->Commit());
    }
    // The pages say WAL when the source is; the copy is better one file, with nothing beside it.
    auto mode = copy->Prepare("PRAGMA journal_mode = DELETE", what + ": setting journal_mode");
    if (!mode.ok()) return mode.status();
    auto row = mode->Step();
    if (!row.ok()) return row.status();
    mode->Reset();
    auto integrity = IntegrityCheck(*copy, what);
    if (!integrity.ok()) return integrity.status();
    if (*integrity != "ok")
      return Status::IoError("the copy of " + Quoted(source_name) + " fails integrity_check (" + *integrity +
                             "): the database is damaged; restore an earlier backup");
    report.integrity = *integrity;
    auto version = TunnelsightVersion(*copy, source_name, what);
    if (!version.ok()) return version.status();
    report.schema_version = *version;
    auto experiments = QueryInt(*copy, "SELECT COUNT(*) FROM experiments", what + ": counting experiments");
    if (!experiments.ok()) return experiments.status();
    report.experiments = static_cast<int>(*experiments);
    auto page_size = QueryInt(*copy, "PRAGMA page_size", what);
    if (!page_size.ok()) return page_size.status();
    report.bytes = static_cast<std::uint64_t>(report.pages) * static_cast<std::uint64_t>(*page_size);
  }  // the copy's connection closes before its file is synced and renamed
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

Result<sqlite::Connection> OpenReadOnly(const fs::path& file) {
  if (!Exists(file)) return Status::NotFound("no database at " + Quoted(file));
  auto db = sqlite::Connection::Open(file, sqlite::Connection::Mode::kReadOnly);
  if (!db.ok()) return db.status();
  sqlite3_busy_timeout(db->get(), SqliteExperimentStore::kBusyTimeoutMs);
  return db;
}

// `db_file` made ready to be replaced: its WAL checkpointed into it and journal_mode DELETE (so no
// -wal or -shm stays beside the name), then held in an exclusive transaction, so that no other
// process reads or writes it until the connection closes. kUnavailable when another process has
// it open. A file SQLite cannot read (the damage a restore mends) gives nullopt, and its -wal is
// kept beside the copy of it.
Result<std::optional<sqlite::Connection>> Quiesce(const fs::path& db_file, const fs::path& kept) {
  const std::string what = "restoring into " + Quoted(db_file);
  auto db = sqlite::Connection::Open(db_file, sqlite::Connection::Mode::kReadWrite);
  if (!db.ok()) return db.status();
  sqlite3_busy_timeout(db->get(), 1000);  // a reader's query ends well within it
  auto mode = db->Prepare("PRAGMA journal_mode = DELETE", what + ": closing its WAL");
  Result<bool> row = mode.ok() ? mode->Step() : Result<bool>(mode.status());
  const int code = sqlite3_errcode(db->get()) & 0xff;
  if (!row.ok() && (code == SQLITE_BUSY || code == SQLITE_LOCKED))
    return Status::Unavailable(Quoted(db_file) + " is open in another process (tunnelsight --db, sqlite3 ...): " +
                               "close it first; nothing was changed");
  if (!row.ok() && (code == SQLITE_NOTADB || code == SQLITE_CORRUPT)) {
    std::error_code ignored;
    if (Exists(WithSuffix(db_file, "-wal"))) fs::rename(WithSuffix(db_file, "-wal"), WithSuffix(kept, "-wal"), ignored);
    fs::remove(WithSuffix(db_file, "-shm"), ignored);
    return std::optional<sqlite::Connection>();
  }
  if (!row.ok()) return row.status();
  const std::string now = *row ? mode->Text(0) : std::string();
  mode->Reset();
  if (now != "delete")
    return Status::Unavailable(Quoted(db_file) + " is open in another process (its journal_mode stays '" + now +
                               "'): close it first; nothing was changed");
  TS_RETURN_IF_ERROR(db->Exec("BEGIN EXCLUSIVE", what + ": locking it"));
  return std::optional<sqlite::Connection>(std::move(*db));
}

}  // namespace

fs::path MigrationBackupPath(const fs::path& db_file, int from_version) {
  return WithSuffix(db_file, (".schema-" + std::to_string(from_version) + ".bak").c_str());
}

Result<BackupReport> WriteBackup(sqlite::Connection& source, const fs::path& source_name, const fs::path& out,
                                 bool replace_existing) {
  auto partial = PartialFile::Create(out);
  if (!partial.ok()) return partial.status();
  auto report = CopyInto(source, source_name, partial->path());
  if (!report.ok()) return report.status();
  TS_RETURN_IF_ERROR(partial->Install(out, replace_existing));
  report->file = out;
  return report;
}

Result<BackupReport> Backup(const fs::path& db_file, const fs::path& out, const BackupOptions& options) {
  std::error_code ec;
  if (fs::equivalent(db_file, out, ec))
    return Status::InvalidArgument("the backup " + Quoted(out) + " would be the database itself");
  if (Exists(out) && !options.replace_existing)
    return Status::AlreadyExists(Quoted(out) + " exists: give another file (--force replaces it)");
  if (Exists(WithSuffix(out, "-wal")))
    return Status::InvalidArgument(Quoted(WithSuffix(out, "-wal")) + " exists: " + Quoted(out) +
                                   " is open as a database (or was not closed cleanly): not replacing it");
  auto source = OpenReadOnly(db_file);
  if (!source.ok()) return source.status();
  auto version = TunnelsightVersion(*source, db_file, "backing up " + Quoted(db_file));
  if (!version.ok()) return version.status();
  return WriteBackup(*source, db_file, out, options.replace_existing);
}

Result<BackupCheck> CheckBackup(const fs::path& backup) {
  const std::string what = "checking the backup " + Quoted(backup);
  auto db = OpenReadOnly(backup);
  if (!db.ok()) return db.status();
  auto tx = sqlite::Transaction::Begin(*db, sqlite::Transaction::Mode::kRead, what);
  if (!tx.ok()) return tx.status();
  auto version = TunnelsightVersion(*db, backup, what);
  if (!version.ok()) return Status::InvalidArgument(what + ": " + version.status().message());
  if (*version > NewestSchemaVersion())
    return Status::InvalidArgument("the backup " + Quoted(backup) + " has schema version " + std::to_string(*version) +
                                   ", newer than this build of tunnelsight knows (" +
                                   std::to_string(NewestSchemaVersion()) + "): restore it with a newer tunnelsight");
  auto integrity = IntegrityCheck(*db, what);
  if (!integrity.ok()) return Status::InvalidArgument(what + ": " + integrity.status().message());
  if (*integrity != "ok")
    return Status::InvalidArgument("the backup " + Quoted(backup) + " fails integrity_check (" + *integrity +
                                   "): not restoring it");
  BackupCheck check;
  check.schema_version = *version;
  auto experiments = QueryInt(*db, "SELECT COUNT(*) FROM experiments", what + ": counting experiments");
  if (!experiments.ok()) return Status::InvalidArgument(what + ": " + experiments.status().message());
  check.experiments = static_cast<int>(*experiments);
  auto pages = QueryInt(*db, "PRAGMA page_count", what);
  auto page_size = QueryInt(*db, "PRAGMA page_size", what);
  if (pages.ok() && page_size.ok()) check.bytes = static_cast<std::uint64_t>(*pages * *page_size);
  TS_RETURN_IF_ERROR(tx->Commit());
  return check;
}

Result<RestoreReport> Restore(const fs::path& backup, const fs::path& db_file) {
  std::error_code ec;
  if (fs::equivalent(db_file, backup, ec))
    return Status::InvalidArgument("the backup " + Quoted(backup) + " is the database itself");
  RestoreReport report;
  auto check = CheckBackup(backup);
  if (!check.ok()) return check.status();
  report.backup = *check;
  const fs::path kept = WithSuffix(db_file, ".before-restore");
  const bool replacing = Exists(db_file);
  if (replacing && Exists(kept))
    return Status::AlreadyExists(Quoted(kept) + " exists (kept by an earlier restore): move it away first");
  // Held to the end: no server starts on the file meanwhile, and one that serves it refuses us.
  auto lock = ExclusiveLock::Take(db_file);
  if (!lock.ok() && lock.status().code() == StatusCode::kUnavailable)
    return Status::Unavailable("cannot restore into " + Quoted(db_file) + " while a tunnelsight-server serves it (" +
                               lock.status().message() + "); nothing was changed");
  if (!lock.ok()) return lock.status();

  auto source = OpenReadOnly(backup);
  if (!source.ok()) return source.status();
  auto partial = PartialFile::Create(db_file);
  if (!partial.ok()) return partial.status();
  auto copied = CopyInto(*source, backup, partial->path());
  if (!copied.ok()) return copied.status();
  if (copied->schema_version > NewestSchemaVersion())  // the backup was replaced since it was checked
    return Status::InvalidArgument("the backup " + Quoted(backup) + " changed while it was restored: not restoring it");
  if (!replacing) {
    TS_RETURN_IF_ERROR(partial->Install(db_file, /*replace=*/false));
    return report;
  }
  partial->CopyModeOf(db_file);
  auto old = Quiesce(db_file, kept);  // holds the old file locked until it goes out of scope
  if (!old.ok()) return old.status();
  // The old file keeps its name as "<db>.before-restore" (a second link: `db_file` never goes
  // missing), then the copy is renamed over `db_file`.
  if (::link(db_file.c_str(), kept.c_str()) != 0)
    return Status::IoError("keeping " + Quoted(db_file) + " as " + Quoted(kept) + ": " + Errno(errno));
  Status installed = partial->Install(db_file, /*replace=*/true);
  if (!installed.ok()) {
    ::unlink(kept.c_str());
    return installed;
  }
  report.kept = kept;
  return report;
}

}  // namespace ts::store
