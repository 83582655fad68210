// Text padded to a column width counted in bytes, as printf's "%-20s" and "%20s" pad: fmt's "{:<20}"
// counts code points instead, so a UTF-8 name (a sensor id, an experiment's name) would come out
// one space wider per multi-byte character than the tables printed before fmt. Text as long as the
// width or longer is returned whole. Pure functions; thread-safe.
#pragma once

#include <string>
#include <string_view>

namespace ts {

// `text`, then spaces up to `width` bytes (printf's "%-<width>s").
inline std::string PadRight(std::string_view text, std::size_t width) {
  std::string out(text);
  if (out.size() < width) out.append(width - out.size(), ' ');
  return out;
}

// Spaces up to `width` bytes, then `text` (printf's "%<width>s").
inline std::string PadLeft(std::string_view text, std::size_t width) {
  std::string out(text.size() < width ? width - text.size() : 0, ' ');
  out += text;
  return out;
}

}  // namespace ts
