#include "test_files.h"

#include <sstream>

namespace ts::import::testing {

namespace fs = std::filesystem;

std::vector<std::string> Lines(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(ReadAll(file));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void WriteLines(const fs::path& file, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  WriteAll(file, text);
}

void EditLine(const fs::path& file, std::size_t line, const std::string& text) {
  std::vector<std::string> lines = Lines(file);
  ASSERT_GE(lines.size(), line) << file;
  lines[line - 1] = text;
  WriteLines(file, lines);
}

void ReplaceInLine(const fs::path& file, std::size_t line, std::string_view from, std::string_view to) {
  std::vector<std::string> lines = Lines(file);
  ASSERT_GE(lines.size(), line) << file;
  std::size_t at = lines[line - 1].find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not on line " << line << " of " << file;
  lines[line - 1].replace(at, from.size(), to);
  WriteLines(file, lines);
}

void EditCell(const fs::path& file, std::size_t line, std::size_t cell, const std::string& text) {
  std::vector<std::string> lines = Lines(file);
  std::vector<std::string> cells;
  std::string& row = lines.at(line - 1);
  for (std::size_t start = 0;;) {
    std::size_t comma = row.find(',', start);
    cells.push_back(row.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  cells.at(cell) = text;
  row.clear();
  for (std::size_t i = 0; i < cells.size(); ++i) row += (i ? "," : "") + cells[i];
  WriteLines(file, lines);
}

void CopyFolder(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from))
    if (entry.is_regular_file()) fs::copy_file(entry.path(), to / entry.path().filename());
}

::testing::AssertionResult ErrorMentions(const Status& status, const std::vector<std::string>& parts) {
  if (status.ok()) return ::testing::AssertionFailure() << "expected an error, got OK";
  if (status.message().find('\n') != std::string::npos)
    return ::testing::AssertionFailure() << "message is not one line: " << status.message();
  for (const std::string& part : parts)
    if (status.message().find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks '" << part << "': " << status.message();
  return ::testing::AssertionSuccess();
}

}  // namespace ts::import::testing
