#include "ts/service/upload_limits.h"

#include <string>

namespace ts::service {
namespace {

constexpr std::size_t kMaxPartBytes = 100;

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}

// Printable, cut short: the path comes from the client and goes into a reply and maybe a log.
std::string Shown(std::string_view path) {
  std::string out;
  for (char c : path.substr(0, 64)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (path.size() > 64) out += "...";
  return "'" + out + "'";
}

}  // namespace

Status CheckUploadPath(std::string_view path) {
  const auto bad = [&](const std::string& why) { return Status::InvalidArgument("path " + Shown(path) + ": " + why); };
  if (path.empty()) return Status::InvalidArgument("path: empty; name the file inside the bundle, e.g. 'sensors.csv'");
  if (path.size() > kMaxUploadPathBytes) return bad("longer than " + std::to_string(kMaxUploadPathBytes) + " bytes");
  if (path.front() == '/') return bad("absolute; paths are relative to the bundle");
  std::size_t parts = 0;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    const std::string_view part = path.substr(start, end - start);
    ++parts;
    if (part.empty()) return bad("an empty part (a doubled or trailing '/')");
    if (part == "." || part == "..") return bad("'.' and '..' are not allowed");
    if (part.front() == '.') return bad("a part starting with '.'");
    if (part.size() > kMaxPartBytes) return bad("a part longer than " + std::to_string(kMaxPartBytes) + " bytes");
    for (char c : part) {
      if (!IsNameChar(c)) return bad("only letters, digits, '.', '_', '-' and '/' are allowed");
    }
    start = end + 1;
  }
  if (parts > kMaxUploadPathParts) return bad("more than " + std::to_string(kMaxUploadPathParts) + " levels deep");
  return Status::Ok();
}

}  // namespace ts::service
