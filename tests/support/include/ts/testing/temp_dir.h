// Files for tests: a private temporary directory and whole-file reads and writes.
// A TempDir is owned by one test (or one test suite) and used from one thread. Failures (a
// directory that cannot be made, a file that cannot be read or written) fail the current test
// through GoogleTest; nothing throws.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ts::testing {

// A fresh directory under std::filesystem::temp_directory_path(), removed with everything in it at
// destruction. Named ts-<tag>-<suite>-<test>-<pid>-<n> (tag and test parts left out when empty or
// outside a test), so concurrent test processes never share one.
class TempDir {
 public:
  explicit TempDir(std::string_view tag = {});
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The bytes of `file`; "" (and a test failure) when it cannot be opened.
std::string ReadAll(const std::filesystem::path& file);
// Replaces `file` with `bytes`; a test failure when that fails.
void WriteAll(const std::filesystem::path& file, std::string_view bytes);

}  // namespace ts::testing
