#include "server_log.h"

#include <charconv>
#include <map>

namespace ts::bench {
namespace {

// The value of `key=` in `line` up to the next space; empty when absent.
std::string_view ValueOf(std::string_view line, std::string_view key) {
  std::size_t at = 0;
  while ((at = line.find(key, at)) != std::string_view::npos) {
    if (at == 0 || line[at - 1] == ' ') {
      const std::size_t begin = at + key.size();
      const std::size_t end = line.find(' ', begin);
      return line.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    }
    at += key.size();
  }
  return {};
}

}  // namespace

std::vector<LoggedRequest> ParseRequestLog(std::string_view text) {
  std::vector<LoggedRequest> out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    const std::string_view client = ValueOf(line, "client="), kind = ValueOf(line, "kind="),
                           duration = ValueOf(line, "duration_ms=");
    double ms = 0;
    if (client.empty() || kind.empty() ||
        std::from_chars(duration.data(), duration.data() + duration.size(), ms).ec != std::errc()) {
      continue;
    }
    out.push_back({std::string(client), std::string(kind), ms});
  }
  return out;
}

std::vector<std::vector<double>> DurationsByClient(const std::vector<LoggedRequest>& requests, std::string_view kind) {
  std::vector<std::vector<double>> out;
  std::map<std::string, std::size_t> slot;
  for (const auto& r : requests) {
    if (r.kind != kind) continue;
    auto [it, added] = slot.try_emplace(r.client, out.size());
    if (added) out.emplace_back();
    out[it->second].push_back(r.duration_ms);
  }
  return out;
}

}  // namespace ts::bench
