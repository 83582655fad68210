// The server's log: one structured line per event on stderr (journald keeps each as one entry),
// each with its time and level. A request:
//   ts=2024-05-01T12:00:00.123Z level=info client=127.0.0.1:50312 kind=get_frame experiment=x duration_ms=1.2
//   outcome=ok
// and any other event:
//   ts=2024-05-01T12:00:00.123Z level=warn msg="--tokens: reread failed: ..."
// Values that are not plain words are quoted, so a client cannot forge fields or lines.
// Formatting is pure; the stderr sink is thread-safe (one write per line under a mutex).
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace ts::net {

struct RequestLogEntry {
  std::chrono::system_clock::time_point at;
  std::string client;      // "127.0.0.1:50312"
  std::string kind;        // "get_frame", "hello", "stream" (for errors about the byte stream) ...
  std::string experiment;  // "" when the request names none (logged as "-")
  double duration_ms = 0;
  std::string outcome;  // "ok" or an error code name ("not_found", ...)
};

enum class LogLevel { kInfo, kWarn, kError };
std::string_view LogLevelName(LogLevel level);  // "info", "warn", "error"

// A request's level by its outcome: info when ok, error when the server failed (internal,
// io_error), warn for what the client asked wrongly or may retry.
LogLevel LogLevelOfOutcome(std::string_view outcome);

// The line for `entry`, without a newline.
std::string FormatRequestLog(const RequestLogEntry& entry);

// The line for an event that is not a request, without a newline.
std::string FormatLogEvent(LogLevel level, std::string_view message,
                           std::chrono::system_clock::time_point at = std::chrono::system_clock::now());

// `value` as is when it is a plain word ([A-Za-z0-9._:/+-]+), else double-quoted with \" \\ and
// \xNN escapes; "-" when empty. A value longer than kMaxLogValueBytes is cut there and quoted,
// with its full size noted ("...(62914560 bytes)"), so that one line stays short.
inline constexpr std::size_t kMaxLogValueBytes = 256;
std::string LogValue(std::string_view value);
std::string LogValue(std::string_view value, std::size_t max_bytes);
// An event's message (the server's own words, which may quote a path or a name) is cut here.
inline constexpr std::size_t kMaxLogMessageBytes = 4096;

// Receives finished log lines (no newline). Must be thread-safe.
using LogSink = std::function<void(const std::string& line)>;

// A sink writing each line plus '\n' to stderr.
LogSink StderrLogSink();

}  // namespace ts::net
