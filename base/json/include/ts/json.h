// JSON for every part of tunnelsight, through nlohmann-json (the one JSON library). Json is the
// document type, its objects keeping their members in the order they were read or inserted.
//
// ParseJson reads the files people hand us (routes, tours, viewpoints) strictly: exactly one RFC
// 8259 value, with optional whitespace and a UTF-8 byte-order mark before it. Beyond what nlohmann
// rejects (comments, trailing commas, single quotes, NaN, leading zeros, bad escapes, lone
// surrogates, ill-formed UTF-8, numbers that overflow a double), it rejects numbers that underflow
// one and duplicate keys in one object. Limits on bytes, nesting depth and the count of values keep
// a hostile file from exhausting memory (kResourceExhausted); every other error is kInvalidArgument.
// Each message is one line, "name:line:column: what", columns counting characters from 1; the
// syntax errors' "what" is nlohmann's. Nothing here throws: nlohmann's exceptions stay inside.
//
// A JsonDocument also says where each of its values starts in the text, for errors about a value
// that parsed but does not fit (a route's waypoint that is not a number). It is move-only (its
// places are its own values' addresses) and immutable once parsed: safe to read from many threads.
#pragma once

#include <cstddef>
#include <string_view>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "ts/status.h"

namespace ts {

using Json = nlohmann::ordered_json;

// "null", "a boolean", "a number", "a string", "an array", "an object": for "expected X, got Y".
std::string_view JsonTypeName(const Json& value);

struct JsonLimits {
  std::size_t max_bytes = std::size_t{64} << 20;
  std::size_t max_depth = 64;  // arrays and objects nested inside one another
  std::size_t max_values = 10'000'000;
};

class JsonDocument {
 public:
  JsonDocument() = default;
  JsonDocument(JsonDocument&&) = default;
  JsonDocument& operator=(JsonDocument&&) = default;
  JsonDocument(const JsonDocument&) = delete;  // a copy's values live elsewhere than its places say
  JsonDocument& operator=(const JsonDocument&) = delete;

  const Json& root() const { return root_; }

  // Byte offset in the parsed text of the first character of `value`, one of root()'s values.
  std::size_t offset(const Json& value) const;
  // Byte offset of the key's opening quote when `value` is an object's member, else offset(value).
  std::size_t key_offset(const Json& value) const;

 private:
  friend class JsonDocumentBuilder;  // json_parse.cpp

  struct Place {
    std::size_t offset = 0;
    std::size_t key_offset = 0;
  };
  Json root_;
  Place root_place_;                               // apart: moving the document moves root_
  std::unordered_map<const Json*, Place> places_;  // every value below the root
};

// The one value `text` spells. Messages start with `name` (a file name) and the line and column.
Result<JsonDocument> ParseJson(std::string_view text, std::string_view name, const JsonLimits& limits = {});

struct JsonLocation {
  std::size_t line = 1;    // LF, CRLF and a lone CR each end a line
  std::size_t column = 1;  // characters (UTF-8 code points) from the start of the line
};
JsonLocation LocateJson(std::string_view text, std::size_t offset);

// "name:line:column: message" as a Status of `code`, the place being `offset` in `text`
// ("line:column: message" when `name` is empty, for a caller that names the file its own way).
Status JsonErrorAt(StatusCode code, std::string_view name, std::string_view text, std::size_t offset,
                   std::string_view message);

}  // namespace ts
