#include "sqlite.h"

#include <climits>

namespace ts::store::sqlite {

Status ErrorStatus(sqlite3* db, int rc, std::string_view what) {
  // The connection's message is more specific ("UNIQUE constraint failed: sensors...") than the
  // code's generic text; without a connection only the code is known.
  std::string message(what);
  message += ": ";
  message += db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  if ((rc & 0xff) == SQLITE_CONSTRAINT) return Status::InvalidArgument(std::move(message));
  return Status::IoError(std::move(message));
}

// ---- Statement

Status Statement::Check(int rc, int index) const {
  if (rc == SQLITE_OK) return Status::Ok();
  return ErrorStatus(sqlite3_db_handle(stmt_.get()), rc,
                     what_ + " (binding parameter " + std::to_string(index) + ")");
}

Status Statement::BindDouble(int index, double value) {
  return Check(sqlite3_bind_double(stmt_.get(), index, value), index);
}

Status Statement::BindInt(int index, std::int64_t value) {
  return Check(sqlite3_bind_int64(stmt_.get(), index, value), index);
}

Status Statement::BindText(int index, std::string_view text) {
  // A null data pointer would bind NULL, not an empty string.
  const char* data = text.data() != nullptr ? text.data() : "";
  return Check(sqlite3_bind_text64(stmt_.get(), index, data, text.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
               index);
}

Status Statement::BindOptional(int index, std::optional<double> value) {
  if (!value) return Check(sqlite3_bind_null(stmt_.get(), index), index);
  return BindDouble(index, *value);
}

Status Statement::BindBlob(int index, std::span<const std::byte> bytes) {
  // sqlite3_bind_blob with a null pointer binds NULL; an empty series is a zero-length blob.
  if (bytes.empty()) return Check(sqlite3_bind_zeroblob(stmt_.get(), index, 0), index);
  return Check(sqlite3_bind_blob64(stmt_.get(), index, bytes.data(), bytes.size(), SQLITE_TRANSIENT), index);
}

Status Statement::BindZeroBlob(int index, std::uint64_t bytes) {
  return Check(sqlite3_bind_zeroblob64(stmt_.get(), index, bytes), index);
}

Result<bool> Statement::Step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return ErrorStatus(sqlite3_db_handle(stmt_.get()), rc, what_);
}

Status Statement::ForEachRow(const std::function<Status()>& read_row) {
  for (;;) {
    Result<bool> row = Step();
    if (!row.ok()) return row.status();
    if (!*row) return Status::Ok();
    TS_RETURN_IF_ERROR(read_row());
  }
}

Status Statement::Run() {
  Result<bool> row = Step();
  Reset();
  if (!row.ok()) return row.status();
  if (*row) return Status::Internal(what_ + ": the statement returned rows where none were expected");
  return Status::Ok();
}

void Statement::Reset() {
  // The step's own error was already reported; reset only repeats it.
  sqlite3_reset(stmt_.get());
}

bool Statement::IsNull(int column) const { return Type(column) == SQLITE_NULL; }

int Statement::Type(int column) const { return sqlite3_column_type(stmt_.get(), column); }

double Statement::Double(int column) const { return sqlite3_column_double(stmt_.get(), column); }

std::int64_t Statement::Int(int column) const { return sqlite3_column_int64(stmt_.get(), column); }

std::string Statement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_.get(), column);
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size));
}

std::span<const std::byte> Statement::Blob(int column) const {
  const void* data = sqlite3_column_blob(stmt_.get(), column);
  const int size = sqlite3_column_bytes(stmt_.get(), column);
  if (data == nullptr) return {};
  return {static_cast<const std::byte*>(data), static_cast<std::size_t>(size)};
}

// ---- Connection

Result<Connection> Connection::Open(const std::filesystem::path& file, Mode mode) {
  sqlite3* raw = nullptr;
  const int flags = mode == Mode::kCreate      ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                    : mode == Mode::kReadWrite ? SQLITE_OPEN_READWRITE
                                               : SQLITE_OPEN_READONLY;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, flags, nullptr);
  Connection db(raw);  // owns the handle even when opening failed
  if (rc != SQLITE_OK) return ErrorStatus(raw, rc, "opening database '" + file.string() + "'");
  sqlite3_extended_result_codes(raw, 1);
  return db;
}

Status Connection::Exec(std::string_view sql, std::string_view what) {
  // sqlite3_exec needs a terminated string; the SQL given may be a view into a larger buffer.
  const std::string text(sql);
  const int rc = sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) return ErrorStatus(db_.get(), rc, what);
  return Status::Ok();
}

Result<Statement> Connection::Prepare(std::string_view sql, std::string_view what) {
  if (sql.size() > static_cast<std::size_t>(INT_MAX)) return Status::Internal(std::string(what) + ": SQL too long");
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(db_.get(), sql.data(), static_cast<int>(sql.size()), &stmt, nullptr);
  Statement statement(stmt, std::string(what));
  if (rc != SQLITE_OK) return ErrorStatus(db_.get(), rc, std::string(what) + " (preparing)");
  if (stmt == nullptr) return Status::Internal(std::string(what) + ": no SQL statement to prepare");
  return statement;
}

std::int64_t Connection::Changes() const { return sqlite3_changes64(db_.get()); }

std::int64_t Connection::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_.get()); }

// ---- Blob

Result<Blob> Blob::Open(Connection& db, const char* table, const char* column, std::int64_t rowid, bool writable,
                        std::string_view what) {
  sqlite3_blob* raw = nullptr;
  const int rc = sqlite3_blob_open(db.get(), "main", table, column, rowid, writable ? 1 : 0, &raw);
  Blob blob(db.get(), raw, rowid, std::string(what));  // owns the handle even when opening failed
  if (rc != SQLITE_OK) return ErrorStatus(db.get(), rc, std::string(what) + " (opening the blob)");
  return blob;
}

Status Blob::MoveTo(std::int64_t rowid) {
  if (rowid == rowid_) return Status::Ok();
  const int rc = sqlite3_blob_reopen(blob_.get(), rowid);
  if (rc != SQLITE_OK) return ErrorStatus(db_, rc, what_ + " (moving to row " + std::to_string(rowid) + ")");
  rowid_ = rowid;
  return Status::Ok();
}

Status Blob::Write(std::span<const std::byte> bytes, std::size_t offset) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX) || offset > static_cast<std::size_t>(INT_MAX))
    return Status::Internal(what_ + ": a blob write past 2 GiB");
  const int rc =
      sqlite3_blob_write(blob_.get(), bytes.data(), static_cast<int>(bytes.size()), static_cast<int>(offset));
  if (rc != SQLITE_OK) return ErrorStatus(db_, rc, what_ + " (writing)");
  return Status::Ok();
}

Status Blob::Read(std::span<std::byte> bytes, std::size_t offset) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX) || offset > static_cast<std::size_t>(INT_MAX))
    return Status::Internal(what_ + ": a blob read past 2 GiB");
  const int rc = sqlite3_blob_read(blob_.get(), bytes.data(), static_cast<int>(bytes.size()), static_cast<int>(offset));
  if (rc != SQLITE_OK) return ErrorStatus(db_, rc, what_ + " (reading)");
  return Status::Ok();
}

// ---- Transaction

Result<Transaction> Transaction::Begin(Connection& db, Mode mode, std::string_view what) {
  const std::string context(what);
  TS_RETURN_IF_ERROR(db.Exec(mode == Mode::kWrite ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED", context + " (begin)"));
  return Transaction(&db, context);
}

Status Transaction::Commit() {
  TS_RETURN_IF_ERROR(db_->Exec("COMMIT", what_ + " (commit)"));
  db_ = nullptr;
  return Status::Ok();
}

Transaction::~Transaction() {
  // Some errors (I/O, full disk) already rolled the transaction back; ROLLBACK would then fail.
  if (db_ != nullptr && sqlite3_get_autocommit(db_->get()) == 0)
    sqlite3_exec(db_->get(), "ROLLBACK", nullptr, nullptr, nullptr);
}

}  // namespace ts::store::sqlite
