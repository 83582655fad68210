// Thin RAII owners of sqlite3* and sqlite3_stmt*, and the one place SQLite result codes become a
// ts::Status ("<what was being done>: <sqlite3_errmsg>"). Internal to ts_store.
//
// Ownership: a Connection closes its handle when destroyed; a Statement finalizes its handle and must
// not outlive the Connection it was prepared on. Thread-safety: none of their own; the store uses
// one Connection under one mutex. Failure: every call that can fail returns Status or Result.
#pragma once

#include <sqlite3.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "ts/status.h"

namespace ts::store::sqlite {

// The Status for result code `rc` on `db`: constraint violations are kInvalidArgument (the caller's
// data broke a rule of the schema), everything else kIoError.
Status ErrorStatus(sqlite3* db, int rc, std::string_view what);

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3_stmt* stmt, std::string what) : stmt_(stmt), what_(std::move(what)) {}

  // Parameter indices start at 1, as in SQLite. Text and blobs are copied by SQLite.
  Status BindDouble(int index, double value);  // NaN binds NULL (SQLite's rule)
  Status BindInt(int index, std::int64_t value);
  Status BindText(int index, std::string_view text);
  Status BindOptional(int index, std::optional<double> value);  // nullopt binds NULL
  Status BindBlob(int index, std::span<const std::byte> bytes);  // empty binds a zero-length blob
  // A blob of `bytes` zeros, never allocated as such: filled afterwards through a Blob.
  Status BindZeroBlob(int index, std::uint64_t bytes);

  // Advances the statement: true when a row is ready to read, false when it has finished.
  Result<bool> Step();
  // Steps a statement that returns no rows to completion, then resets it for reuse.
  Status Run();
  // Steps through every row, calling `read_row` while the row is current; stops at the first error,
  // of the step or of `read_row`.
  Status ForEachRow(const std::function<Status()>& read_row);
  // Makes the statement ready to run again; bindings are kept until rebound.
  void Reset();

  // Column indices start at 0. Valid only after Step() returned true.
  bool IsNull(int column) const;
  int Type(int column) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB or SQLITE_NULL
  double Double(int column) const;
  std::int64_t Int(int column) const;
  std::string Text(int column) const;
  // The blob's bytes, valid until the next Step, Reset or destruction.
  std::span<const std::byte> Blob(int column) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  Status Check(int rc, int index) const;

  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
  std::string what_;  // what the statement does, for error messages
};

class Connection {
 public:
  enum class Mode {
    kCreate,     // read-write, created when missing
    kReadWrite,  // read-write, an existing file only
    kReadOnly,   // read only, an existing file only (WAL still needs its -shm: made when missing)
  };
  // Opens `file` (by default read-write, creating it if missing). Errors name the file.
  static Result<Connection> Open(const std::filesystem::path& file, Mode mode = Mode::kCreate);

  sqlite3* get() const { return db_.get(); }
  // Runs `sql` (one or more statements, no rows wanted). `what` says what it does, for errors.
  Status Exec(std::string_view sql, std::string_view what);
  // Prepares one statement. `what` says what it does, for errors.
  Result<Statement> Prepare(std::string_view sql, std::string_view what);
  // Rows changed by the last finished INSERT, UPDATE or DELETE.
  std::int64_t Changes() const;
  std::int64_t LastInsertRowId() const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  explicit Connection(sqlite3* db) : db_(db) {}

  std::unique_ptr<sqlite3, Closer> db_;
};

// Incremental I/O on one blob column (sqlite3_blob_*): reads and writes parts of a stored blob, so
// that a series is written in pieces rather than bound whole. It cannot change a blob's length.
// Must not outlive its Connection; a change to its row by other means than Write ends it (SQLite
// "expires" the handle, and Read and Write then fail).
class Blob {
 public:
  // The blob in `column` of row `rowid` of `table` (names as in the schema, unquoted), for reading
  // and, when `writable`, writing. `what` says what it is for, for errors.
  static Result<Blob> Open(Connection& db, const char* table, const char* column, std::int64_t rowid, bool writable,
                           std::string_view what);
  // The same column of row `rowid` of the same table (cheaper than opening another).
  Status MoveTo(std::int64_t rowid);
  Status Write(std::span<const std::byte> bytes, std::size_t offset);
  Status Read(std::span<std::byte> bytes, std::size_t offset);

 private:
  struct Closer {
    void operator()(sqlite3_blob* b) const { sqlite3_blob_close(b); }
  };
  Blob(sqlite3* db, sqlite3_blob* blob, std::int64_t rowid, std::string what)
      : db_(db), blob_(blob), rowid_(rowid), what_(std::move(what)) {}

  sqlite3* db_ = nullptr;
  std::unique_ptr<sqlite3_blob, Closer> blob_;
  std::int64_t rowid_ = 0;
  std::string what_;
};

// A transaction that rolls back unless committed: BEGIN IMMEDIATE for writes (takes the write lock at
// once, so a concurrent writer waits in busy_timeout rather than failing mid-way), BEGIN DEFERRED for
// reads (one consistent snapshot across several SELECTs).
class Transaction {
 public:
  enum class Mode { kRead, kWrite };
  static Result<Transaction> Begin(Connection& db, Mode mode, std::string_view what);

  Transaction(Transaction&& other) noexcept : db_(std::exchange(other.db_, nullptr)), what_(std::move(other.what_)) {}
  Transaction& operator=(Transaction&&) = delete;
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();

  Status Commit();

 private:
  Transaction(Connection* db, std::string what) : db_(db), what_(std::move(what)) {}

  Connection* db_;  // null once committed, rolled back or moved from
  std::string what_;
};

}  // namespace ts::store::sqlite
