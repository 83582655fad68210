// Which file under a web root answers an HTTP request target, and how it is labelled: the
// Content-Type by extension and the Cache-Control. The target is percent-decoded; "/" and any folder
// mean its index.html. Nothing outside the root is ever named: a ".." segment, a dot file, or a
// symbolic link leading out of the root is refused.
//
// Pure functions over the file system (no I/O beyond stat and realpath); thread-safe.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "ts/status.h"

namespace ts::http {

struct StaticFile {
  std::filesystem::path path;  // canonical, inside the root
  std::string content_type;    // e.g. "text/html; charset=utf-8"
  std::string cache_control;   // "no-cache", or a long max-age for a content-hashed name
};

// The file `target` (e.g. "/", "/app.js?v=2") names under `root`: kInvalidArgument for a target that
// is not an absolute path or a bad %-escape (400), kPermissionDenied for ".." or a link out of the
// root (403), kNotFound when there is no such regular file (404). Messages name the target.
Result<StaticFile> ResolveStaticFile(const std::filesystem::path& root, std::string_view target);

// "text/javascript; charset=utf-8" for "x.js": html, js, mjs, css, json, png, svg, wasm, map, txt;
// "application/octet-stream" for anything else.
std::string ContentTypeOf(const std::filesystem::path& file);

// "no-cache" (revalidate every time: index.html and every plainly named file), or
// "public, max-age=31536000, immutable" for a name holding a content hash ("app.3f9c2a1b.js").
std::string CacheControlOf(const std::filesystem::path& file);

}  // namespace ts::http
