#include "ts/testing/temp_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>
#include <system_error>

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

// Parameterised test names hold '/': keep each name one path component.
std::string PathSafe(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.';
    if (!plain) c = '_';
  }
  return out;
}

}  // namespace

TempDir::TempDir(std::string_view tag) {
  static std::atomic<int> counter{0};
  std::string name = "ts-";
  if (!tag.empty()) name += PathSafe(tag) + "-";
  if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info(); test != nullptr)
    name += PathSafe(std::string(test->test_suite_name()) + "-" + test->name()) + "-";
  name += std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  path_ = fs::temp_directory_path() / name;
  std::error_code ec;
  fs::remove_all(path_, ec);  // left over from a crashed run with the same pid
  fs::create_directories(path_, ec);
  if (ec) ADD_FAILURE() << "cannot create " << path_ << ": " << ec.message();
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << file;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteAll(const fs::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_TRUE(out.good()) << "cannot write " << file;
}

}  // namespace ts::testing
