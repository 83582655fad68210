#include "file_follower.h"

#include <system_error>

namespace ts::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kReadChunkBytes = 1 << 20;

}  // namespace

Result<FileFollower> FileFollower::Open(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Status::NotFound(path.string() + ": file not found");
  FileFollower follower(path);
  follower.in_.open(path, std::ios::binary);
  if (!follower.in_) return Status::NotFound(path.string() + ": file not found");
  return follower;
}

Result<std::vector<FileLine>> FileFollower::Read(std::size_t max_lines) {
  std::vector<FileLine> lines;
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path_, ec);
  if (ec) return Status::IoError(path_.string() + ": cannot read: " + ec.message());
  if (size < offset_) {
    return Status::IoError(path_.string() + ": the file shrank from " + std::to_string(offset_) + " to " +
                           std::to_string(size) + " bytes; a followed file may only grow");
  }
  std::string chunk;
  while (lines.size() < max_lines && offset_ < size) {
    // Complete lines already held come first.
    if (const auto end = partial_.find('\n'); end != std::string::npos) {
      lines.push_back({next_line_++, partial_.substr(0, end)});
      partial_.erase(0, end + 1);
      continue;
    }
    chunk.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kReadChunkBytes, size - offset_)));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset_));
    in_.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in_.gcount());
    if (got == 0) return Status::IoError(path_.string() + ": cannot read at byte " + std::to_string(offset_));
    partial_.append(chunk.data(), got);
    offset_ += got;
  }
  // What was read may hold further complete lines.
  for (auto end = partial_.find('\n'); lines.size() < max_lines && end != std::string::npos;
       end = partial_.find('\n')) {
    lines.push_back({next_line_++, partial_.substr(0, end)});
    partial_.erase(0, end + 1);
  }
  return lines;
}

std::vector<FileLine> FileFollower::Finish() {
  std::vector<FileLine> lines;
  for (auto end = partial_.find('\n'); end != std::string::npos; end = partial_.find('\n')) {
    lines.push_back({next_line_++, partial_.substr(0, end)});
    partial_.erase(0, end + 1);
  }
  if (!partial_.empty()) lines.push_back({next_line_++, partial_});
  partial_.clear();
  return lines;
}

}  // namespace ts::cli
