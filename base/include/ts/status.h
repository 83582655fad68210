// Status and Result<T>: the error values every tunnelsight library returns.
//
// A Status is cheap when OK (no allocation) and carries a code plus a one-line, user-facing
// message otherwise, and, for a refused request, the request field it concerns (what an
// ErrorReply names: "experiment", "nx", "waypoints"; "" when no one field is to blame).
// Result<T> holds either a value or a non-OK Status. Neither throws; both are
// safe to copy and move between threads (no shared state).
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace ts {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,    // the caller's input is malformed or out of range
  kNotFound,           // a named thing (experiment, sensor, file) does not exist
  kAlreadyExists,      // a name is taken
  kPermissionDenied,   // missing or insufficient token
  kResourceExhausted,  // a size limit was exceeded
  kUnavailable,        // the peer or service cannot be reached
  kIoError,            // the file system or database failed
  kInternal,           // a broken invariant: a bug
};

std::string_view StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message, std::string field = {})
      : code_(code), message_(std::move(message)), field_(std::move(field)) {}

  static Status Ok() { return Status(); }
  // `field`: the request field to blame, when the error refuses a request.
  static Status InvalidArgument(std::string m, std::string field = {}) {
    return {StatusCode::kInvalidArgument, std::move(m), std::move(field)};
  }
  static Status NotFound(std::string m, std::string field = {}) {
    return {StatusCode::kNotFound, std::move(m), std::move(field)};
  }
  static Status AlreadyExists(std::string m, std::string field = {}) {
    return {StatusCode::kAlreadyExists, std::move(m), std::move(field)};
  }
  static Status PermissionDenied(std::string m, std::string field = {}) {
    return {StatusCode::kPermissionDenied, std::move(m), std::move(field)};
  }
  static Status ResourceExhausted(std::string m, std::string field = {}) {
    return {StatusCode::kResourceExhausted, std::move(m), std::move(field)};
  }
  static Status Unavailable(std::string m, std::string field = {}) {
    return {StatusCode::kUnavailable, std::move(m), std::move(field)};
  }
  static Status IoError(std::string m, std::string field = {}) {
    return {StatusCode::kIoError, std::move(m), std::move(field)};
  }
  static Status Internal(std::string m, std::string field = {}) {
    return {StatusCode::kInternal, std::move(m), std::move(field)};
  }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // The request field this error concerns; "" when none (or OK).
  const std::string& field() const { return field_; }
  // The same error naming `field`, the request field to blame. An OK status stays OK, fieldless.
  Status WithField(std::string field) const& { return ok() ? Status() : Status(code_, message_, std::move(field)); }
  Status WithField(std::string field) && {
    if (!ok()) field_ = std::move(field);
    return std::move(*this);
  }
  // "OK", or "<code name>: <message>".
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
  std::string field_;
};

// Either a T or a non-OK Status. REQUIRES: a Status passed in is not OK.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Status status) : state_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    assert(!std::get<Status>(state_).ok());
  }

  bool ok() const { return std::holds_alternative<T>(state_); }
  // The error, or OK when a value is held.
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(state_); }

  // REQUIRES: ok().
  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> state_;
};

inline std::string_view StatusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "OK";
    case StatusCode::kInvalidArgument: return "invalid argument";
    case StatusCode::kNotFound: return "not found";
    case StatusCode::kAlreadyExists: return "already exists";
    case StatusCode::kPermissionDenied: return "permission denied";
    case StatusCode::kResourceExhausted: return "resource exhausted";
    case StatusCode::kUnavailable: return "unavailable";
    case StatusCode::kIoError: return "I/O error";
    case StatusCode::kInternal: return "internal error";
  }
  return "unknown";
}

inline std::string Status::ToString() const {
  if (ok()) return "OK";
  return std::string(StatusCodeName(code_)) + ": " + message_;
}

}  // namespace ts

// Returns early from the enclosing function with the Status of `expr` when it is not OK.
#define TS_RETURN_IF_ERROR(expr)              \
  do {                                        \
    ::ts::Status ts_status_ = (expr);         \
    if (!ts_status_.ok()) return ts_status_;  \
  } while (false)
