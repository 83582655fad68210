// ParseJson: nlohmann's own parser, driven through its SAX interface so that the document is built
// here. That is what lets us know where each value starts (nlohmann's DOM keeps no positions),
// refuse a duplicate key (nlohmann keeps the last), refuse an underflowing number (nlohmann reads 0)
// and stop at the depth and count limits before a hostile file has taken the memory.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <iterator>
#include <string>
#include <system_error>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ts/json.h"

namespace ts {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

constexpr std::size_t kMaxQuoted = 60;  // bytes of the input a message quotes

// Where to cut `text` at most `at` bytes in without splitting a UTF-8 character.
std::size_t CharacterBoundary(std::string_view text, std::size_t at) {
  if (at >= text.size()) return text.size();
  while (at > 0 && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) --at;
  return at;
}

// `text` in single quotes for a message, shortened, control characters (they would split the
// line) as '?'.
std::string Quoted(std::string_view text) {
  const std::size_t cut = CharacterBoundary(text, kMaxQuoted);
  std::string out = "'";
  for (char c : text.substr(0, cut)) out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  return out + (cut < text.size() ? "...'" : "'");
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column 2: "
// (the place is given our way: columns in characters, and at the token's start), and with what it
// quotes after "last read: " shortened: for a string never closed, that is the rest of the file.
std::string NlohmannMessage(std::string_view what) {
  if (what.starts_with("[json.exception.")) {
    if (const std::size_t end = what.find("] "); end != std::string_view::npos) what.remove_prefix(end + 2);
  }
  if (what.starts_with("parse error")) {
    if (const std::size_t end = what.find(": "); end != std::string_view::npos) what.remove_prefix(end + 2);
  }
  constexpr std::string_view kQuote = "last read: '";
  const std::size_t from = what.find(kQuote);
  if (from == std::string_view::npos) return std::string(what);
  const std::size_t start = from + kQuote.size();
  std::size_t end = what.rfind("'; expected");
  if (end == std::string_view::npos || end < start) end = what.size() - 1;  // the closing quote
  if (end - start <= kMaxQuoted) return std::string(what);
  const std::size_t cut = CharacterBoundary(what, start + kMaxQuoted);
  return std::string(what.substr(0, cut)) + "..." + std::string(what.substr(end));
}

// An iterator over the text that counts the bytes nlohmann's lexer takes: the only way to know,
// at each SAX event, how far it has read (the events carry no position).
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* at, std::size_t* taken) : at_(at), taken_(taken) {}
  reference operator*() const { return *at_; }
  CountingIterator& operator++() {
    ++at_;
    ++*taken_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  friend bool operator==(const CountingIterator& a, const CountingIterator& b) { return a.at_ == b.at_; }

 private:
  const char* at_;
  std::size_t* taken_;
};

}  // namespace

// The SAX handler nlohmann::ordered_json::sax_parse calls (the json_sax interface).
//
// Where a value starts: the lexer reads no further than a token's end when it reports one, except
// after a number (one byte of look-ahead), whose end we work out from its spelling instead. So
// from where the event before left off, past whitespace and the one ',' or ':' that may stand
// between, is where the next token starts.
class JsonDocumentBuilder {
 public:
  JsonDocumentBuilder(std::string_view text, std::string_view name, const JsonLimits& limits, const std::size_t& taken)
      : text_(text), name_(name), limits_(limits), taken_(taken) {
    if (text.starts_with(kBom)) after_event_ = kBom.size();  // nlohmann skips it
  }

  bool null() { return AddAt(NextToken(), nullptr, taken_); }
  bool boolean(bool value) { return AddAt(NextToken(), value, taken_); }
  bool number_integer(std::int64_t value) {
    const std::size_t at = NextToken();
    // An integer is spelled without leading zeros or '+', so by its digits; "-0" is a double's
    // minus zero, which nlohmann would read as the integer 0.
    if (value == 0 && text_[at] == '-') return AddAt(at, -0.0, at + 2);
    return AddAt(at, value, at + std::to_string(value).size());
  }
  bool number_unsigned(std::uint64_t value) {
    const std::size_t at = NextToken();
    return AddAt(at, value, at + std::to_string(value).size());
  }
  bool number_float(double parsed, const std::string& spelled) {
    const std::size_t at = NextToken();
    // from_chars, unlike the strtod nlohmann uses, reports an underflow (nlohmann reports overflow).
    double value = 0;
    const auto [end, error] = std::from_chars(spelled.data(), spelled.data() + spelled.size(), value);
    if (error == std::errc::result_out_of_range)
      return Fail(StatusCode::kInvalidArgument, at, "number " + Quoted(spelled) + " is out of the range of a double");
    // nlohmann spells the point as the C locale's decimal point, which from_chars may not read.
    if (error != std::errc() || end != spelled.data() + spelled.size()) value = parsed;
    return AddAt(at, value, at + spelled.size());
  }
  bool string(std::string& value) { return AddAt(NextToken(), std::move(value), taken_); }
  bool binary(Json::binary_t&) { return Fail(StatusCode::kInvalidArgument, NextToken(), "binary value"); }

  bool start_object(std::size_t) { return Open(Json::object()); }
  bool start_array(std::size_t) { return Open(Json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(std::string& key) {
    const std::size_t at = NextToken();
    after_event_ = taken_;
    Frame& object = open_.back();
    if (!object.keys.insert(key).second) return Fail(StatusCode::kInvalidArgument, at, "duplicate key " + Quoted(key));
    key_ = std::move(key);
    key_offset_ = at;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const Json::exception& error) {
    // `position` counts the bytes read, the end of the input as one more: the error is in the
    // token from where the last event left off up to there.
    const std::size_t end = std::min(position, text_.size());
    std::size_t at = SkipSpace(after_event_);
    if (at + 1 < end && (text_[at] == ',' || text_[at] == ':')) at = SkipSpace(at + 1);
    at = std::min(at, end);
    const std::string message = NlohmannMessage(error.what());
    if (error.id == 406)
      return Fail(StatusCode::kInvalidArgument, at,
                  "number " + Quoted(last_token) + " is out of the range of a double");
    // Inside a string, the byte the lexer stopped at says more than the string's start.
    if (at < text_.size() && text_[at] == '"' && message.find("invalid string") != std::string::npos &&
        message.find("missing closing quote") == std::string::npos && end > at)
      at = end - 1;
    if (at < text_.size() && (text_[at] == ']' || text_[at] == '}') && PreviousToken(at) == ',')
      return Fail(StatusCode::kInvalidArgument, at, std::string("trailing comma before '") + text_[at] + "'");
    return Fail(StatusCode::kInvalidArgument, at, message);
  }

  // After sax_parse: the document, or the first error.
  Result<JsonDocument> Finish(bool parsed) {
    if (!error_.ok()) return error_;
    if (!parsed || !open_.empty()) return Status::Internal(std::string(name_) + ": the JSON parser stopped early");
    std::size_t next = 1;  // places_[0] is the root's
    document_.root_place_ = places_.front();
    Index(document_.root_, next);
    return std::move(document_);
  }

 private:
  struct Frame {
    Json* node;
    std::unordered_set<std::string> keys;  // an object's, for duplicates: O(1) where the object's own search is O(n)
  };

  std::size_t SkipSpace(std::size_t at) const {
    while (at < text_.size() && IsSpace(text_[at])) ++at;
    return at;
  }
  std::size_t NextToken() const {
    std::size_t at = SkipSpace(after_event_);
    if (at < text_.size() && (text_[at] == ',' || text_[at] == ':')) at = SkipSpace(at + 1);
    return at;
  }
  // The last character before `at` that is not whitespace, or '\0'.
  char PreviousToken(std::size_t at) const {
    while (at > 0 && IsSpace(text_[at - 1])) --at;
    return at > 0 ? text_[at - 1] : '\0';
  }

  bool Fail(StatusCode code, std::size_t at, std::string_view message) {
    error_ = JsonErrorAt(code, name_, text_, at, message);
    return false;
  }

  // Puts `value`, which starts at `at` and ends at `end`, where the events so far say it belongs.
  bool AddAt(std::size_t at, Json value, std::size_t end) {
    after_event_ = end;
    return Insert(at, std::move(value)) != nullptr;
  }

  Json* Insert(std::size_t at, Json value) {
    if (++values_ > limits_.max_values) {
      Fail(StatusCode::kResourceExhausted, at, "more than " + std::to_string(limits_.max_values) + " values");
      return nullptr;
    }
    const bool member = !open_.empty() && open_.back().node->is_object();
    places_.push_back({at, member ? key_offset_ : at});
    if (open_.empty()) {
      document_.root_ = std::move(value);
      return &document_.root_;
    }
    Json& parent = *open_.back().node;
    if (!member) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    return &(parent[key_] = std::move(value));
  }

  bool Open(Json empty) {
    const std::size_t at = NextToken();
    after_event_ = taken_;
    if (open_.size() + 1 > limits_.max_depth)
      return Fail(StatusCode::kResourceExhausted, at,
                  "nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
    Json* node = Insert(at, std::move(empty));
    if (node == nullptr) return false;
    open_.push_back({node, {}});
    return true;
  }

  bool Close() {
    after_event_ = taken_;
    open_.pop_back();
    return true;
  }

  // Gives each value below `value` its place: the values come in the order their events came.
  void Index(const Json& value, std::size_t& next) {
    if (!value.is_structured()) return;
    for (const Json& child : value) {
      document_.places_.emplace(&child, places_[next++]);
      Index(child, next);
    }
  }

  std::string_view text_;
  std::string_view name_;
  JsonLimits limits_;
  const std::size_t& taken_;  // bytes the lexer has read
  std::size_t after_event_ = 0;
  std::size_t values_ = 0;
  std::vector<Frame> open_;  // the arrays and objects being read, innermost last
  std::string key_;
  std::size_t key_offset_ = 0;
  std::vector<JsonDocument::Place> places_;  // in event order
  JsonDocument document_;
  Status error_;
};

Result<JsonDocument> ParseJson(std::string_view text, std::string_view name, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    return Status::ResourceExhausted(std::string(name) + ": input is larger than " + std::to_string(limits.max_bytes) +
                                     " bytes");
  std::size_t taken = 0;
  JsonDocumentBuilder builder(text, name, limits, taken);
  bool parsed = false;
  try {
    parsed = Json::sax_parse(CountingIterator(text.data(), &taken), CountingIterator(text.data() + text.size(), &taken),
                             &builder);
  } catch (const Json::exception& e) {
    return Status::Internal(std::string(name) + ": " + e.what());  // sax_parse reports errors to the builder
  }
  return builder.Finish(parsed);
}

}  // namespace ts
