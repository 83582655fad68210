#include "ts/cmdline/values.h"

#include <CLI/CLI.hpp>

#include <cmath>

namespace ts::cmdline {

CLI::Option* AddOption(CLI::App& app, const std::string& name, const std::string& metavar,
                       std::function<Status(std::string_view text)> store, const std::string& description) {
  auto keep = [name, store = std::move(store)](const std::string& text) {
    // CLI11 reports a ValidationError as "NAME: message"; Parse turns it into a value again.
    if (Status s = store(text); !s.ok()) throw CLI::ValidationError(name, s.message());
  };
  CLI::Option* option = app.add_option_function<std::string>(name, keep, description);
  // Stored as read, so that the last occurrence wins and the first bad value in command-line order
  // is the one reported.
  option->type_name(metavar)->trigger_on_parse();
  return option;
}

Status NotA(std::string_view text, std::string_view what) {
  return Status::InvalidArgument("'" + std::string(text) + "' is not " + std::string(what));
}

std::optional<double> ParseNumber(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::vector<int>> ParseDimensions(std::string_view text, std::size_t count, int lo, int hi) {
  std::vector<int> sides;
  std::size_t start = 0;
  while (sides.size() < count) {
    const std::size_t end = sides.size() + 1 == count ? text.size() : text.find('x', start);
    if (end == std::string_view::npos) return std::nullopt;
    const auto side = ParseWhole<int>(text.substr(start, end - start));
    if (!side || *side < lo || *side > hi) return std::nullopt;
    sides.push_back(*side);
    start = end + 1;
  }
  return sides;
}

Parser<double> Number(std::string what, double lo, double hi) {
  return [what = std::move(what), lo, hi](std::string_view text) -> Result<double> {
    const std::optional<double> v = ParseNumber(text);
    if (!v || *v < lo || *v > hi) return NotA(text, what);
    return *v;
  };
}

Parser<std::string> Text(std::string what) {
  return [what = std::move(what)](std::string_view text) -> Result<std::string> {
    if (text.empty()) return NotA(text, what);
    return std::string(text);
  };
}

Parser<std::string> Verbatim() {
  return [](std::string_view text) -> Result<std::string> { return std::string(text); };
}

Parser<std::vector<int>> Dimensions(std::string what, std::size_t count, int lo, int hi) {
  return [what = std::move(what), count, lo, hi](std::string_view text) -> Result<std::vector<int>> {
    auto sides = ParseDimensions(text, count, lo, hi);
    if (!sides) return NotA(text, what);
    return std::move(*sides);
  };
}

}  // namespace ts::cmdline
