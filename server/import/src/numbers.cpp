#include "numbers.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <system_error>

namespace ts::import {
namespace {

// What from_chars needs: no blanks, no leading '+'. An empty result means "not a number".
std::string_view Prepare(std::string_view text) {
  text = Trim(text);
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

template <typename T>
std::optional<T> ParseFinite(std::string_view text) {
  text = Prepare(text);
  if (text.empty()) return std::nullopt;
  T value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// Shortest round-trip text, in plain decimal when that stays short ("100000", "0.00007") and in
// scientific notation otherwise ("1e-30"); either form parses back to the same bits.
template <typename T>
std::string FormatShortest(T value) {
  constexpr std::ptrdiff_t kMaxFixed = 20;
  std::array<char, 64> buf{};
  auto fixed = std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed);
  if (fixed.ec == std::errc() && fixed.ptr - buf.data() <= kMaxFixed) return std::string(buf.data(), fixed.ptr);
  auto any = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  if (any.ec != std::errc()) return "nan";  // cannot happen with 64 bytes; reads back as missing
  return std::string(buf.data(), any.ptr);
}

}  // namespace

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

std::optional<double> ParseDouble(std::string_view text) { return ParseFinite<double>(text); }
std::optional<float> ParseFloat(std::string_view text) { return ParseFinite<float>(text); }

bool IsMissingCell(std::string_view text) {
  text = Trim(text);
  return text.empty() || text == "NaN";
}

std::string FormatDouble(double value) { return FormatShortest(value); }
std::string FormatFloat(float value) { return FormatShortest(value); }

}  // namespace ts::import
