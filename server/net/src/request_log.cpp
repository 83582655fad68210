#include "ts/net/request_log.h"

#include <cstdio>
#include <ctime>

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
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(ms % 1000));
  return buf;
}

}  // namespace

std::string LogValue(std::string_view value) {
  if (value.empty()) return "-";
  std::string suffix;
  if (value.size() > kMaxLogValueBytes) {
    suffix = "...(" + std::to_string(value.size()) + " bytes)";
    value = value.substr(0, kMaxLogValueBytes);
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
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out + suffix + "\"";
}

std::string FormatRequestLog(const RequestLogEntry& e) {
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.1f", e.duration_ms);
  return "ts=" + Timestamp(e.at) + " client=" + LogValue(e.client) + " kind=" + LogValue(e.kind) +
         " experiment=" + LogValue(e.experiment) + " duration_ms=" + duration + " outcome=" + LogValue(e.outcome);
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
