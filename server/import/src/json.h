// A small, strict JSON reader (RFC 8259) for the files people hand the importers, such as routes.
//
// Accepts exactly one value with optional whitespace around it: objects, arrays, strings (every
// escape, \uXXXX with surrogate pairs, UTF-8 checked), numbers in JSON's own grammar parsed by
// std::from_chars, true, false and null. Rejected on purpose: comments, trailing commas, single
// quotes, NaN/Infinity, leading zeros or '+', numbers beyond a double's range (over- and underflow),
// lone surrogates, duplicate keys in one object, a byte-order mark (the caller strips one if it
// wants to). Limits on bytes, nesting depth and the count of values keep a hostile file from
// exhausting the stack or memory (kResourceExhausted); every other error is kInvalidArgument.
// Each message is one line, "name:line:column: what", columns counting characters from 1.
// Values are plain data: copyable, immutable once parsed, safe to share between threads.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ts/status.h"

namespace ts::import {

// In the order of JsonValue's alternatives.
enum class JsonType { kNull, kBool, kNumber, kString, kArray, kObject };

// "null", "a boolean", "a number", "a string", "an array", "an object": for "expected X, got Y".
std::string_view JsonTypeName(JsonType type);

struct JsonMember;

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<JsonMember>;  // members in file order, keys unique
  using Data = std::variant<std::nullptr_t, bool, double, std::string, Array, Object>;

  JsonValue() = default;
  JsonValue(Data data, std::size_t offset);  // defined below, where JsonMember is complete (clang needs it)

  JsonType type() const { return static_cast<JsonType>(data_.index()); }
  // REQUIRES: type() is the matching kind.
  bool boolean() const { return std::get<bool>(data_); }
  double number() const { return std::get<double>(data_); }
  const std::string& string() const { return std::get<std::string>(data_); }
  const Array& array() const { return std::get<Array>(data_); }
  const Object& object() const { return std::get<Object>(data_); }

  // The member's value, or nullptr when absent or when this is not an object.
  const JsonValue* Find(std::string_view key) const;

  // Byte offset of the value's first character in the parsed text (for LocateJson).
  std::size_t offset() const { return offset_; }

 private:
  Data data_;
  std::size_t offset_ = 0;
};

struct JsonMember {
  std::string key;
  std::size_t key_offset = 0;  // byte offset of the key's opening quote
  JsonValue value;
};

inline JsonValue::JsonValue(Data data, std::size_t offset) : data_(std::move(data)), offset_(offset) {}

struct JsonLimits {
  std::size_t max_bytes = std::size_t{64} << 20;
  std::size_t max_depth = 64;  // arrays and objects nested inside one another
  std::size_t max_values = 10'000'000;
};

// The one value `text` spells. Messages start with `name` (a file name) and the line and column.
Result<JsonValue> ParseJson(std::string_view text, std::string_view name, const JsonLimits& limits = {});

struct JsonLocation {
  std::size_t line = 1;    // LF, CRLF and a lone CR each end a line
  std::size_t column = 1;  // characters (UTF-8 code points) from the start of the line
};
JsonLocation LocateJson(std::string_view text, std::size_t offset);

// "name:line:column: message" as a Status of `code`, the place being `offset` in `text`.
Status JsonErrorAt(StatusCode code, std::string_view name, std::string_view text, std::size_t offset,
                   std::string_view message);

}  // namespace ts::import
