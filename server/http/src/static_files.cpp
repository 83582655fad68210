#include "ts/http/static_files.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <system_error>
#include <utility>

namespace ts::http {
namespace {

namespace fs = std::filesystem;

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Result<std::string> PercentDecode(std::string_view path, std::string_view target) {
  std::string out;
  out.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') {
      out += path[i];
      continue;
    }
    const int hi = i + 2 < path.size() ? HexValue(path[i + 1]) : -1;
    const int lo = i + 2 < path.size() ? HexValue(path[i + 2]) : -1;
    if (hi < 0 || lo < 0) return Status::InvalidArgument("bad %-escape in '" + std::string(target) + "'");
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// Whether `inner` is `outer` or below it (both canonical).
bool Inside(const fs::path& outer, const fs::path& inner) {
  auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

// A name with a dot- or dash-separated part of at least 8 hex digits: its content decides its name.
bool Hashed(const std::string& name) {
  std::size_t run = 0;
  for (char c : name) {
    if (std::isxdigit(static_cast<unsigned char>(c)) != 0) {
      ++run;
    } else {
      if (run >= 8 && (c == '.' || c == '-')) return true;
      run = 0;
    }
  }
  return false;
}

}  // namespace

Result<StaticFile> ResolveStaticFile(const fs::path& root, std::string_view target) {
  const std::string_view path = target.substr(0, target.find_first_of("?#"));
  if (path.empty() || path.front() != '/') {
    return Status::InvalidArgument("'" + std::string(target) + "' is not an absolute path");
  }
  auto decoded = PercentDecode(path, target);
  if (!decoded.ok()) return decoded.status();
  if (decoded->find('\0') != std::string::npos || decoded->find('\\') != std::string::npos) {
    return Status::InvalidArgument("'" + std::string(target) + "' holds a NUL or a backslash");
  }
  fs::path relative;
  std::string_view rest = *decoded;
  while (!rest.empty()) {
    const std::size_t slash = rest.find('/');
    const std::string_view segment = rest.substr(0, slash);
    rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
    if (segment.empty() || segment == ".") continue;
    if (segment == "..") return Status::PermissionDenied("'" + std::string(target) + "' leads out of the web root");
    if (segment.front() == '.') return Status::NotFound("no file '" + std::string(target) + "'");
    relative /= fs::path(std::string(segment));
  }
  std::error_code ec;
  const fs::path canonical_root = fs::canonical(root, ec);
  if (ec) return Status::NotFound("no web root '" + root.string() + "'");
  fs::path file = canonical_root / relative;
  if (fs::is_directory(file, ec)) file /= "index.html";
  const fs::path canonical_file = fs::canonical(file, ec);
  if (ec) return Status::NotFound("no file '" + std::string(target) + "'");
  if (!Inside(canonical_root, canonical_file)) {
    return Status::PermissionDenied("'" + std::string(target) + "' leads out of the web root (a link)");
  }
  if (!fs::is_regular_file(canonical_file, ec)) return Status::NotFound("no file '" + std::string(target) + "'");
  return StaticFile{canonical_file, ContentTypeOf(file), CacheControlOf(file)};
}

std::string ContentTypeOf(const fs::path& file) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 10> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".png", "image/png"},
      {".svg", "image/svg+xml"},
      {".wasm", "application/wasm"},
      {".map", "application/json"},
      {".txt", "text/plain; charset=utf-8"},
  }};
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [known, type] : kTypes) {
    if (ext == known) return std::string(type);
  }
  return "application/octet-stream";
}

std::string CacheControlOf(const fs::path& file) {
  const std::string name = file.filename().string();
  if (file.extension() == ".html" || !Hashed(name)) return "no-cache";
  return "public, max-age=31536000, immutable";
}

}  // namespace ts::http
