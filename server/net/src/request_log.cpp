#include "ts/net/request_log.h"

#include <fmt/format.h>

#include <cstdio>
#include <ctime>
#include <iterator>

#include "ts/mutex.h"

namespace ts::net {
namespace {

bool Plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == ':' || c == '/' || c == '+' || c == '-';
}

std::string Timestamp(std::chrono::system_clock::time_point at) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(at.time_since_epoch()).count();
  const std::time_t secs = static_cast<std::time_t>(ms / 1000);
  std::tm utc{};
  gmtime_r(&secs, &utc);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                     utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(ms % 1000));
}

}  // namespace

std::string LogValue(std::string_view value) { return LogValue(value, kMaxLogValueBytes); }

std::string LogValue(std::string_view value, std::size_t max_bytes) {
  if (value.empty()) return "-";
  std::string suffix;
  if (value.size() > max_bytes) {
    suffix = "...(" + std::to_string(value.size()) + " bytes)";
    value = value.substr(0, max_bytes);
  }
  bool plain = suffix.empty();
  for (char c : value) plain = plain && Plain(c);
  if (plain) return std::string(value);
  std::string out = "\"";
  for (char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      fmt::format_to(std::back_inserter(out), "\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out + suffix + "\"";
}

std::string_view LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarn:
      return "warn";
    case LogLevel::kError:
      return "error";
  }
  return "error";
}

LogLevel LogLevelOfOutcome(std::string_view outcome) {
  if (outcome == "ok") return LogLevel::kInfo;
  if (outcome == "internal" || outcome == "io_error") return LogLevel::kError;
  return LogLevel::kWarn;
}

std::string FormatRequestLog(const RequestLogEntry& e) {
  return fmt::format("ts={} level={} client={} kind={} experiment={} duration_ms={:.1f} outcome={}", Timestamp(e.at),
                     LogLevelName(LogLevelOfOutcome(e.outcome)), LogValue(e.client), LogValue(e.kind),
                     LogValue(e.experiment), e.duration_ms, LogValue(e.outcome));
}

std::string FormatLogEvent(LogLevel level, std::string_view message, std::chrono::system_clock::time_point at) {
  return fmt::format("ts={} level={} msg={}", Timestamp(at), LogLevelName(level),
                     LogValue(message, kMaxLogMessageBytes));
}

LogSink StderrLogSink() {
  return [](const std::string& line) {
    static ts::Mutex mu;
    ts::MutexLock lock(mu);
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace ts::net
