// The limits on bundle uploads (proto/README.md, "Writes") and the check of a file path inside an
// uploaded bundle: one place for every number, so that the service, its tests and the
// documentation agree. Pure values and functions, thread-safe.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ts/status.h"

namespace ts::service {

struct UploadLimits {
  std::uint64_t max_upload_bytes = std::uint64_t{1} << 30;  // BeginUploadRequest.total_bytes: 1 GiB
  std::size_t max_chunk_bytes = std::size_t{8} << 20;       // UploadChunkRequest.data: 8 MiB
  std::size_t max_files = 64;                               // distinct paths in one upload
  std::size_t max_uploads_per_token = 4;                    // begun and neither imported nor dropped
  std::size_t max_uploads = 32;                             // the same, all tokens together
  std::chrono::minutes idle_timeout{10};                    // an upload untouched this long is dropped
};

// The longest path, and the most '/'-separated parts, a file of an upload may have.
inline constexpr std::size_t kMaxUploadPathBytes = 200;
inline constexpr std::size_t kMaxUploadPathParts = 4;

// OK when `path` is a safe relative path inside an upload: 1 to 4 parts separated by single '/',
// each of 1 to 100 characters from [A-Za-z0-9._-] not starting with '.' (so no "", ".", "..",
// hidden or absolute names), at most 200 bytes in all. kInvalidArgument saying what is wrong
// otherwise; the message quotes at most the first 64 bytes of `path`.
Status CheckUploadPath(std::string_view path);

}  // namespace ts::service
