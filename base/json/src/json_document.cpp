#include <algorithm>
#include <string>

#include "ts/json.h"

namespace ts {

std::string_view JsonTypeName(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return "an unknown value";  // binary or discarded: never from JSON text
}

std::size_t JsonDocument::offset(const Json& value) const {
  if (&value == &root_) return root_place_.offset;
  const auto it = places_.find(&value);
  return it == places_.end() ? 0 : it->second.offset;
}

std::size_t JsonDocument::key_offset(const Json& value) const {
  if (&value == &root_) return root_place_.key_offset;
  const auto it = places_.find(&value);
  return it == places_.end() ? 0 : it->second.key_offset;
}

JsonLocation LocateJson(std::string_view text, std::size_t offset) {
  JsonLocation at;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < end && text[i + 1] == '\n') ++i;
      ++at.line;
      at.column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++at.column;  // continuation bytes belong to the character before them
    }
  }
  return at;
}

Status JsonErrorAt(StatusCode code, std::string_view name, std::string_view text, std::size_t offset,
                   std::string_view message) {
  const JsonLocation at = LocateJson(text, offset);
  std::string out(name);
  if (!out.empty()) out += ":";
  out += std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
  out += message;
  return Status(code, std::move(out));
}

}  // namespace ts
