// Typed option values for ts::cmdline declarations, one piece for every program: a number in a
// range, a whole number, a choice of words, sizes such as WxH, non-empty text. A parser reads the
// whole text or refuses it with kInvalidArgument "'TEXT' is not WHAT", WHAT in the program's words
// ("a number from 1 to 256"); AddOption declares "--name METAVAR" with one, so that a value is
// checked and stored in one place, as it is read, and a bad one is the one line
// "--name: 'TEXT' is not WHAT". Pure; thread-safe.
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ts/cmdline/parse.h"
#include "ts/status.h"

namespace ts::cmdline {

template <typename T>
using Parser = std::function<Result<T>(std::string_view text)>;

// Declares `name` ("--db", or an operand's "NAME") taking one value, shown as METAVAR in the help.
// `store` runs as each occurrence is read; its non-OK Status refuses the value, reported
// "NAME: <its message>". For use inside a Declaration: Parse and Help catch what CLI11 throws there.
CLI::Option* AddOption(CLI::App& app, const std::string& name, const std::string& metavar,
                       std::function<Status(std::string_view text)> store, const std::string& description);

// The same, storing what `parse` makes of the text into `into`.
template <typename T, typename V>
CLI::Option* AddOption(CLI::App& app, const std::string& name, const std::string& metavar, T& into, Parser<V> parse,
                       const std::string& description) {
  return AddOption(
      app, name, metavar,
      [&into, parse = std::move(parse)](std::string_view text) -> Status {
        auto value = parse(text);
        if (!value.ok()) return value.status();
        into = std::move(value).value();
        return Status::Ok();
      },
      description);
}

// kInvalidArgument "'TEXT' is not WHAT".
Status NotA(std::string_view text, std::string_view what);

// The whole text as a finite number ("1.5", "-3", "1e3"; not " 1", "1x", "nan", "inf").
std::optional<double> ParseNumber(std::string_view text);

// The whole text as a decimal whole number of type T (no sign for unsigned types, no spaces).
template <std::integral T>
std::optional<T> ParseWhole(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

// `count` whole numbers joined by 'x' ("640x360", "100x16x16"), each from `lo` to `hi`.
std::optional<std::vector<int>> ParseDimensions(std::string_view text, std::size_t count, int lo, int hi);

// A finite number from `lo` to `hi`.
Parser<double> Number(std::string what, double lo = -std::numeric_limits<double>::infinity(),
                      double hi = std::numeric_limits<double>::infinity());

// A whole number from `lo` to `hi`.
template <std::integral T>
Parser<T> Whole(std::string what, T lo, T hi) {
  return [what = std::move(what), lo, hi](std::string_view text) -> Result<T> {
    const std::optional<T> v = ParseWhole<T>(text);
    if (!v || *v < lo || *v > hi) return NotA(text, what);
    return *v;
  };
}

// Any text but the empty one (a file name, a name).
Parser<std::string> Text(std::string what);

// The text as given, even empty (a token, a path checked when it is opened).
Parser<std::string> Verbatim();

// One of the words of `choices`, as the value paired with it.
template <typename T>
Parser<T> OneOf(std::vector<std::pair<std::string, T>> choices, std::string what) {
  return [choices = std::move(choices), what = std::move(what)](std::string_view text) -> Result<T> {
    for (const auto& [word, value] : choices) {
      if (text == word) return value;
    }
    return NotA(text, what);
  };
}

// ParseDimensions as a parser.
Parser<std::vector<int>> Dimensions(std::string what, std::size_t count, int lo, int hi);

}  // namespace ts::cmdline
