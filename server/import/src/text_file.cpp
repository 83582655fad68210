#include "text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

namespace ts::import {

Status CheckReadableFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Status::NotFound(path.string() + ": file not found");
  if (std::filesystem::is_directory(path, ec)) return Status::InvalidArgument(path.string() + ": is a folder");
  return Status::Ok();
}

Result<std::string> ReadTextFile(const std::filesystem::path& path) {
  TS_RETURN_IF_ERROR(CheckReadableFile(path));
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path.string() + ": cannot open: " + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::IoError(path.string() + ": read failed");
  return text;
}

Status WriteTextFile(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Status::IoError(tmp.string() + ": cannot create: " + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return Status::IoError(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return Status::IoError(path.string() + ": cannot replace: " + why);
  }
  return Status::Ok();
}

Status ErrorAt(const std::filesystem::path& path, std::size_t line, std::string_view message) {
  std::string out = path.string();
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  out += message;
  return Status::InvalidArgument(std::move(out));
}

std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  // Control characters (a quoted cell may hold a line break) would split the one-line message.
  for (char c : text.substr(0, kMax)) out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
  if (text.size() > kMax) out += "...";
  out += "'";
  return out;
}

}  // namespace ts::import
