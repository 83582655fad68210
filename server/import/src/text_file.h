// Reading a whole text file, and the "file:line: what" prefix every import error starts with.
// Thread-safe (no state).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "ts/status.h"

namespace ts::import {

// The file's bytes. kNotFound when it does not exist, kIoError when it cannot be read.
Result<std::string> ReadTextFile(const std::filesystem::path& path);

// What ReadTextFile refuses before opening: kNotFound "PATH: file not found", kInvalidArgument
// "PATH: is a folder". Shared with the readers that read a file in pieces (csv_file.h).
Status CheckReadableFile(const std::filesystem::path& path);

// Writes `text` to `path` through a temporary file in the same folder, so a failed write never
// leaves half a file under the real name.
Status WriteTextFile(const std::filesystem::path& path, std::string_view text);

// "path:line: message" (or "path: message" when line is 0), as an invalid-argument Status.
Status ErrorAt(const std::filesystem::path& path, std::size_t line, std::string_view message);

// `text` in single quotes, shortened to 60 characters, for quoting bad input in a message.
std::string Quote(std::string_view text);

}  // namespace ts::import
