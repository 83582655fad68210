// A text file that another program keeps appending lines to (a data logger's CSV), read as it
// grows: each call hands out the complete lines added since the last one, with their line numbers.
// A last line without its line end is held back until it is completed, or until Finish says the
// writer is done. The file must only grow; one that shrinks (rewritten, truncated) is an error, not
// something to guess about. Not thread-safe: one feeder owns one follower.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ts/status.h"

namespace ts::cli {

struct FileLine {
  std::int64_t number = 0;  // 1-based
  std::string text;         // without its '\n'
};

class FileFollower {
 public:
  // kNotFound "PATH: file not found" when it cannot be opened.
  static Result<FileFollower> Open(const std::filesystem::path& path);

  // Up to `max_lines` complete lines added since the last call (none when the file has not grown).
  // kIoError when the file cannot be read or is now shorter than what was read of it.
  Result<std::vector<FileLine>> Read(std::size_t max_lines);
  // After the writer is done: the lines held back (read beyond `max_lines`), the last one complete
  // even without its line end. Call Read until it returns none first.
  std::vector<FileLine> Finish();

  const std::filesystem::path& path() const { return path_; }

 private:
  explicit FileFollower(std::filesystem::path path) : path_(std::move(path)) {}

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t offset_ = 0;  // bytes consumed
  std::string partial_;       // the start of a line whose '\n' has not come yet
  std::int64_t next_line_ = 1;
};

}  // namespace ts::cli
