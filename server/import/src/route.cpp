#include "ts/import/route.h"

#include <system_error>

#include "numbers.h"
#include "route_formats.h"
#include "text_file.h"

namespace ts::import {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

Status TooLarge(std::string_view name) {
  return Status::ResourceExhausted(std::string(name) + ": a route file holds at most " +
                                   std::to_string(kMaxRouteBytes) + " bytes");
}

}  // namespace

std::string TimeBeforePrevious(double time_s, double previous_s) {
  return "time " + FormatDouble(time_s) + " is before the previous waypoint's " + FormatDouble(previous_s);
}

Result<std::vector<core::Waypoint>> ReadRoute(const std::filesystem::path& file) {
  const std::string name = file.string();
  // Checked before reading, so that a huge file is never pulled into memory.
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxRouteBytes) return TooLarge(name);
  Result<std::string> text = ReadTextFile(file);
  if (!text.ok()) return text.status();
  return ParseRoute(*text, name);
}

Result<std::vector<core::Waypoint>> ParseRoute(std::string_view text, std::string_view file_name_for_errors) {
  if (text.size() > kMaxRouteBytes) return TooLarge(file_name_for_errors);
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string_view::npos && (text[first] == '[' || text[first] == '{');
  return json ? ParseRouteJson(text, file_name_for_errors) : ParseRouteCsv(text, file_name_for_errors);
}

}  // namespace ts::import
