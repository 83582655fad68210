#include "json.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <system_error>
#include <utility>

#include "text_file.h"
#include "utf8.h"

namespace ts::import {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// An unexpected character as a message names it: 'x', or the byte's value when not printable.
std::string Describe(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte > 0x20 && byte < 0x7F) return std::string("'") + c + "'";
  constexpr std::string_view kHex = "0123456789ABCDEF";
  return std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 0xF];
}

// JSON's number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?, the whole of `t`.
bool IsJsonNumber(std::string_view t) {
  std::size_t i = 0;
  const std::size_t n = t.size();
  auto digits = [&] {
    const std::size_t from = i;
    while (i < n && IsDigit(t[i])) ++i;
    return i > from;
  };
  if (i < n && t[i] == '-') ++i;
  if (i < n && t[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < n && t[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == n;
}

void AppendUtf8(std::string& out, std::uint32_t cp) {
  auto put = [&](std::uint32_t byte) { out += static_cast<char>(byte); };
  if (cp < 0x80) {
    put(cp);
  } else if (cp < 0x800) {
    put(0xC0 | (cp >> 6));
    put(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    put(0xE0 | (cp >> 12));
    put(0x80 | ((cp >> 6) & 0x3F));
    put(0x80 | (cp & 0x3F));
  } else {
    put(0xF0 | (cp >> 18));
    put(0x80 | ((cp >> 12) & 0x3F));
    put(0x80 | ((cp >> 6) & 0x3F));
    put(0x80 | (cp & 0x3F));
  }
}

// The four hex digits after "\u" at `at`, or nothing.
std::optional<std::uint32_t> Hex4(std::string_view s, std::size_t at) {
  if (at + 4 > s.size()) return std::nullopt;
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const char c = s[at + k];
    std::uint32_t digit = 0;
    if (IsDigit(c)) {
      digit = static_cast<std::uint32_t>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      digit = static_cast<std::uint32_t>(c - 'a' + 10);
    } else if (c >= 'A' && c <= 'F') {
      digit = static_cast<std::uint32_t>(c - 'A' + 10);
    } else {
      return std::nullopt;
    }
    value = value * 16 + digit;
  }
  return value;
}

// Recursive descent over the text; the depth limit bounds the recursion.
class Parser {
 public:
  Parser(std::string_view text, std::string_view name, const JsonLimits& limits)
      : text_(text), name_(name), limits_(limits) {}

  Result<JsonValue> ParseDocument() {
    if (text_.size() > limits_.max_bytes)
      return Status::ResourceExhausted(std::string(name_) + ": input is larger than " +
                                       std::to_string(limits_.max_bytes) + " bytes");
    SkipSpace();
    if (AtEnd()) return Fail(pos_, "the input holds no JSON value");
    Result<JsonValue> value = ParseValue(0);
    if (!value.ok()) return value;
    SkipSpace();
    if (!AtEnd()) return Fail(pos_, "unexpected " + Describe(text_[pos_]) + " after the JSON value");
    return value;
  }

 private:
  Status Fail(std::size_t offset, std::string_view message) const {
    return JsonErrorAt(StatusCode::kInvalidArgument, name_, text_, offset, message);
  }
  Status Exhausted(std::size_t offset, std::string_view message) const {
    return JsonErrorAt(StatusCode::kResourceExhausted, name_, text_, offset, message);
  }
  Status EndsInside(std::string_view what, std::size_t opened_at) const {
    const JsonLocation at = LocateJson(text_, opened_at);
    return Fail(pos_, "the input ends inside the " + std::string(what) + " opened at " + std::to_string(at.line) +
                          ":" + std::to_string(at.column));
  }

  bool AtEnd() const { return pos_ >= text_.size(); }
  void SkipSpace() {
    while (!AtEnd() && IsSpace(text_[pos_])) ++pos_;
  }

  // `depth`: the arrays and objects around this value.
  Result<JsonValue> ParseValue(std::size_t depth) {
    SkipSpace();
    if (AtEnd()) return Fail(pos_, "expected a value, got the end of the input");
    if (++values_ > limits_.max_values)
      return Exhausted(pos_, "more than " + std::to_string(limits_.max_values) + " values");
    const char c = text_[pos_];
    if (c == '{' || c == '[') {
      if (depth + 1 > limits_.max_depth)
        return Exhausted(pos_, "nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
      return c == '{' ? ParseObject(depth + 1) : ParseArray(depth + 1);
    }
    if (c == '"') {
      const std::size_t start = pos_;
      Result<std::string> s = ParseString();
      if (!s.ok()) return s.status();
      return JsonValue(std::move(s).value(), start);
    }
    // '+' and '.' cannot start a JSON number, but a message naming "invalid number '+1'" helps.
    if (c == '-' || c == '+' || c == '.' || IsDigit(c)) return ParseNumber();
    if (IsLetter(c)) return ParseLiteral();
    return Fail(pos_, "expected a value, got " + Describe(c));
  }

  Result<JsonValue> ParseArray(std::size_t level) {
    const std::size_t start = pos_++;
    JsonValue::Array items;
    SkipSpace();
    if (!AtEnd() && text_[pos_] == ']') {
      ++pos_;
      return JsonValue(std::move(items), start);
    }
    while (true) {
      Result<JsonValue> item = ParseValue(level);
      if (!item.ok()) return item;
      items.push_back(std::move(item).value());
      SkipSpace();
      if (AtEnd()) return EndsInside("array", start);
      const char c = text_[pos_];
      if (c == ']') {
        ++pos_;
        return JsonValue(std::move(items), start);
      }
      if (c != ',') return Fail(pos_, "expected ',' or ']' after an array element, got " + Describe(c));
      ++pos_;
      SkipSpace();
      if (!AtEnd() && text_[pos_] == ']') return Fail(pos_, "trailing comma before ']'");
    }
  }

  Result<JsonValue> ParseObject(std::size_t level) {
    const std::size_t start = pos_++;
    JsonValue::Object members;
    SkipSpace();
    if (!AtEnd() && text_[pos_] == '}') {
      ++pos_;
      return JsonValue(std::move(members), start);
    }
    while (true) {
      SkipSpace();
      if (AtEnd()) return EndsInside("object", start);
      if (text_[pos_] != '"') return Fail(pos_, "expected a string key, got " + Describe(text_[pos_]));
      JsonMember member;
      member.key_offset = pos_;
      Result<std::string> key = ParseString();
      if (!key.ok()) return key.status();
      member.key = std::move(key).value();
      SkipSpace();
      if (AtEnd()) return EndsInside("object", start);
      if (text_[pos_] != ':')
        return Fail(pos_, "expected ':' after the key " + Quote(member.key) + ", got " + Describe(text_[pos_]));
      ++pos_;
      Result<JsonValue> value = ParseValue(level);
      if (!value.ok()) return value;
      member.value = std::move(value).value();
      members.push_back(std::move(member));
      SkipSpace();
      if (AtEnd()) return EndsInside("object", start);
      const char c = text_[pos_];
      if (c == '}') {
        ++pos_;
        TS_RETURN_IF_ERROR(CheckUniqueKeys(members));
        return JsonValue(std::move(members), start);
      }
      if (c != ',') return Fail(pos_, "expected ',' or '}' after an object member, got " + Describe(c));
      ++pos_;
      SkipSpace();
      if (!AtEnd() && text_[pos_] == '}') return Fail(pos_, "trailing comma before '}'");
    }
  }

  // Names the first repeated key in file order. Sorting keeps a huge object from costing n^2.
  Status CheckUniqueKeys(const JsonValue::Object& members) const {
    if (members.size() < 2) return Status::Ok();
    std::vector<std::pair<std::string_view, std::size_t>> keys;
    keys.reserve(members.size());
    for (const JsonMember& m : members) keys.emplace_back(m.key, m.key_offset);
    std::sort(keys.begin(), keys.end());
    std::optional<std::size_t> first;
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (keys[i].first == keys[i - 1].first && (!first || keys[i].second < keys[*first].second)) first = i;
    if (!first) return Status::Ok();
    return Fail(keys[*first].second, "duplicate key " + Quote(keys[*first].first));
  }

  // At the opening quote; leaves pos_ after the closing one.
  Result<std::string> ParseString() {
    const std::size_t start = pos_++;
    std::string out;
    while (true) {
      if (AtEnd()) return Fail(start, "the string starting here is never closed");
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c == '\\') {
        TS_RETURN_IF_ERROR(ParseEscape(out));
      } else if (c < 0x20) {
        return Fail(pos_, "unescaped control character " + Describe(text_[pos_]) + " in a string");
      } else if (c < 0x80) {
        out += text_[pos_++];
      } else {
        const std::size_t n = Utf8SequenceLength(text_, pos_);
        if (n == 0) return Fail(pos_, "invalid UTF-8 in a string");
        out.append(text_.substr(pos_, n));
        pos_ += n;
      }
    }
  }

  // At a backslash inside a string; appends what the escape stands for.
  Status ParseEscape(std::string& out) {
    const std::size_t start = pos_;
    if (pos_ + 1 >= text_.size()) return Fail(start, "the input ends inside an escape");
    const char e = text_[pos_ + 1];
    constexpr std::string_view kFrom = "\"\\/bfnrt", kTo = "\"\\/\b\f\n\r\t";
    if (std::size_t k = kFrom.find(e); k != std::string_view::npos) {
      out += kTo[k];
      pos_ += 2;
      return Status::Ok();
    }
    if (e != 'u') return Fail(start, "invalid escape: a backslash before " + Describe(e));
    std::optional<std::uint32_t> unit = Hex4(text_, pos_ + 2);
    if (!unit) return Fail(start, "invalid \\u escape: expected four hex digits");
    pos_ += 6;
    std::uint32_t cp = *unit;
    const std::string spelled(text_.substr(start, 6));
    if (cp >= 0xDC00 && cp <= 0xDFFF) return Fail(start, "unpaired surrogate " + spelled);
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      std::optional<std::uint32_t> low;
      if (pos_ + 1 < text_.size() && text_[pos_] == '\\' && text_[pos_ + 1] == 'u') low = Hex4(text_, pos_ + 2);
      if (!low || *low < 0xDC00 || *low > 0xDFFF) return Fail(start, "unpaired surrogate " + spelled);
      pos_ += 6;
      cp = 0x10000 + ((cp - 0xD800) << 10) + (*low - 0xDC00);
    }
    AppendUtf8(out, cp);
    return Status::Ok();
  }

  // The whole run of number-like characters is the token, so "01" or "1.e5" is named entire.
  Result<JsonValue> ParseNumber() {
    const std::size_t start = pos_;
    std::size_t end = pos_;
    while (end < text_.size() &&
           (IsDigit(text_[end]) || IsLetter(text_[end]) || std::string_view(".+-_").find(text_[end]) != std::string_view::npos))
      ++end;
    const std::string_view token = text_.substr(start, end - start);
    if (!IsJsonNumber(token)) return Fail(start, "invalid number " + Quote(token));
    double value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range)
      return Fail(start, "number " + Quote(token) + " is out of the range of a double");
    if (ec != std::errc() || ptr != token.data() + token.size()) return Fail(start, "invalid number " + Quote(token));
    pos_ = end;
    return JsonValue(value, start);
  }

  Result<JsonValue> ParseLiteral() {
    const std::size_t start = pos_;
    std::size_t end = pos_;
    while (end < text_.size() && (IsLetter(text_[end]) || IsDigit(text_[end]) || text_[end] == '_')) ++end;
    const std::string_view token = text_.substr(start, end - start);
    pos_ = end;
    if (token == "true") return JsonValue(true, start);
    if (token == "false") return JsonValue(false, start);
    if (token == "null") return JsonValue(nullptr, start);
    return Fail(start, "invalid token " + Quote(token));
  }

  std::string_view text_;
  std::string_view name_;
  JsonLimits limits_;
  std::size_t pos_ = 0;
  std::size_t values_ = 0;
};

}  // namespace

std::string_view JsonTypeName(JsonType type) {
  switch (type) {
    case JsonType::kNull: return "null";
    case JsonType::kBool: return "a boolean";
    case JsonType::kNumber: return "a number";
    case JsonType::kString: return "a string";
    case JsonType::kArray: return "an array";
    case JsonType::kObject: return "an object";
  }
  return "an unknown value";
}

const JsonValue* JsonValue::Find(std::string_view key) const {
  if (type() != JsonType::kObject) return nullptr;
  for (const JsonMember& m : object())
    if (m.key == key) return &m.value;
  return nullptr;
}

Result<JsonValue> ParseJson(std::string_view text, std::string_view name, const JsonLimits& limits) {
  return Parser(text, name, limits).ParseDocument();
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
  out += ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
  out += message;
  return Status(code, std::move(out));
}

}  // namespace ts::import
