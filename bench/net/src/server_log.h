// The server's per-request log (one line per request on stderr: "ts=... client=HOST:PORT kind=dose
// experiment=... duration_ms=5.6 outcome=ok", server/net/src/request_log.cpp), read back so that
// the report can set the server's own handling time (from the request handed to its handler to
// the reply handed back: queueing on the workers and the computation) beside what the client saw.
// Pure functions; thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ts::bench {

struct LoggedRequest {
  std::string client;  // "127.0.0.1:50312"
  std::string kind;    // "dose", "playback", ...
  double duration_ms = 0;
};

// The request lines of `text`; other lines are skipped.
std::vector<LoggedRequest> ParseRequestLog(std::string_view text);

// The durations of requests of `kind`, one list per client connection, connections in the order
// of their first request of that kind.
std::vector<std::vector<double>> DurationsByClient(const std::vector<LoggedRequest>& requests, std::string_view kind);

}  // namespace ts::bench
