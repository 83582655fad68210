#include "fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace ts::fuzz {
namespace {

namespace fs = std::filesystem;

// Removes the scratch directory when the process exits normally (libFuzzer's -runs and
// -max_total_time both end with exit()).
struct Scratch {
  fs::path path;
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/ts-fuzz-XXXXXX";
    Require(mkdtemp(pattern.data()) != nullptr, "cannot make a scratch directory under $TMPDIR");
    path = pattern;
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

void Require(bool ok, std::string_view what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

void DumpThreadsIfAsked(std::string_view why) {
  const char* file = std::getenv("TS_FUZZ_STALL_DUMP");
  if (file == nullptr || *file == 0) return;
  std::fprintf(stderr, "fuzz: %.*s: writing every thread's stack to %s\n", static_cast<int>(why.size()), why.data(),
               file);
  const std::string command = "gdb -p " + std::to_string(getpid()) +
                              " -batch -ex 'thread apply all bt' >'" + std::string(file) + "' 2>&1";
  if (std::system(command.c_str()) != 0) std::fprintf(stderr, "fuzz: gdb did not run\n");
}

const fs::path& ScratchDir() {
  static Scratch scratch;
  return scratch.path;
}

void WriteFile(const fs::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  Require(static_cast<bool>(out), "cannot write " + file.string());
}

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  Require(static_cast<bool>(in), "cannot read " + file.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string_view> SplitParts(const std::uint8_t* data, std::size_t size, std::size_t max_parts) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < max_parts) {
    const std::size_t nul = rest.find('\0');
    if (nul == std::string_view::npos) break;
    parts.push_back(rest.substr(0, nul));
    rest.remove_prefix(nul + 1);
  }
  parts.push_back(rest);
  return parts;
}

}  // namespace ts::fuzz
