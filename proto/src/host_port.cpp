#include "ts/proto/host_port.h"

#include <charconv>

namespace ts::proto {

Result<std::pair<std::string, std::uint16_t>> ParseHostPort(std::string_view text) {
  auto bad = [&] {
    return Status::InvalidArgument("'" + std::string(text) + "' is not HOST:PORT (e.g. 127.0.0.1:7420)");
  };
  std::string_view host, port;
  if (text.starts_with('[')) {  // [IPv6]:PORT
    const auto close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') return bad();
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) return bad();
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (host.find(':') != std::string_view::npos) return bad();  // bare IPv6 needs brackets
  }
  if (host.empty() || port.empty() || port.size() > 5) return bad();
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (ec != std::errc() || end != port.data() + port.size() || value > 65535) return bad();
  return std::pair{std::string(host), static_cast<std::uint16_t>(value)};
}

}  // namespace ts::proto
