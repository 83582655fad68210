// The one parser of "HOST:PORT" addresses, shared by the client library (ts::client::ParseHostPort,
// the viewer's --server) and tunnelsight-server's --listen. Pure text parsing: nothing is resolved,
// so HOST may be a name, an IPv4 literal or a bracketed IPv6 literal; a caller that needs a literal
// address (the server) checks that itself. Thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "ts/status.h"

namespace ts::proto {

// "HOST:PORT" -> (HOST, PORT), e.g. "127.0.0.1:7420", "localhost:80", "[::1]:7420" (host "::1").
// HOST is non-empty and holds no ':' unless bracketed (a bare "::1:80" is ambiguous and refused);
// PORT is 1 to 5 decimal digits, at most 65535 (0 allowed: "pick a free port" to a server).
// kInvalidArgument naming the text otherwise.
Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text);

}  // namespace ts::proto
