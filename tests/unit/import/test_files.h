// Helpers for the importer tests: a private temporary folder per test (ts::testing::TempDir) and
// small verbs that copy and edit real files in it. Not thread-safe; one per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"
#include "ts/testing/temp_dir.h"

namespace ts::import::testing {

// The shared helpers (tests/support), under the names these tests use.
using ::ts::testing::ReadAll;
using ::ts::testing::TempDir;
using ::ts::testing::WriteAll;

// The file's lines without their line breaks.
std::vector<std::string> Lines(const std::filesystem::path& file);
void WriteLines(const std::filesystem::path& file, const std::vector<std::string>& lines);
// Replaces the text of 1-based line `line`.
void EditLine(const std::filesystem::path& file, std::size_t line, const std::string& text);
// Replaces the first `from` in 1-based line `line` by `to`; fails the test when absent.
void ReplaceInLine(const std::filesystem::path& file, std::size_t line, std::string_view from, std::string_view to);
// Sets cell `cell` (0-based) of 1-based line `line` of a comma-separated file to `text`.
void EditCell(const std::filesystem::path& file, std::size_t line, std::size_t cell, const std::string& text);
// Copies every file of folder `from` into a new folder `to`.
void CopyFolder(const std::filesystem::path& from, const std::filesystem::path& to);

// Asserts that `status` failed and that its message holds each of `parts`.
::testing::AssertionResult ErrorMentions(const Status& status, const std::vector<std::string>& parts);

}  // namespace ts::import::testing
